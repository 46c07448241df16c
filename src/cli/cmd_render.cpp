// `hernav render scene.yaml --pose x,z,heading -o view.png`: one camera view as a PNG.
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "hernav/cli/cli.hpp"
#include "hernav/core/log.hpp"
#include "hernav/plot/plot.hpp"
#include "hernav/sim/renderer.hpp"

namespace hernav::cli {

void add_render_command(CLI::App& app) {
  struct Options {
    std::string scene;
    std::vector<double> pose;
    std::string output = "view.png";
    std::string depth_output;
    ConfigOptions config;
  };
  auto options = std::make_shared<Options>();
  auto* render = app.add_subcommand("render", "render the camera view at one pose into a PNG");
  render->add_option("scene", options->scene, "scene.yaml")->required()->check(CLI::ExistingFile);
  render->add_option("--pose", options->pose, "x,z,heading (heading 0..3: +z, -x, -z, +x); default: the start")
      ->delimiter(',')
      ->expected(3);
  render->add_option("-o,--output", options->output, "PNG file to write");
  render->add_option("--depth", options->depth_output, "also write depth as a 16-bit PNG in millimetres");
  render->add_option("--config", options->config.file, "config for the camera (sim.camera.*)");
  render->add_option("--set", options->config.overrides, "override a config key (repeatable)")->type_name("KEY=VALUE");
  render->callback([options] {
    const Config config = options->config.load();
    sim::CameraConfig camera = config.sim.camera;
    camera.depth = !options->depth_output.empty();
    const sim::Scene scene = sim::load_scene(options->scene);
    sim::CameraPose pose{scene.start, 0.0};
    if (!options->pose.empty()) {
      for (const double v : options->pose)
        if (!std::isfinite(v)) fail("--pose: x, z and heading must be finite numbers, got ", v);
      const double heading = options->pose[2];
      if (heading != std::floor(heading) || heading < 0 || heading > 3)
        fail("--pose: heading must be 0, 1, 2 or 3, got ", heading);
      pose = sim::camera_pose({options->pose[0], options->pose[1]}, static_cast<int>(heading));
    }
    const sim::GlContext context(config.sim.renderer);
    // The look training would see: sim.randomize previews a room's randomised look.
    sim::Renderer renderer(context, scene, camera, sim::randomized_appearance(scene, camera, config.sim.randomize));
    const sim::Frame frame = renderer.render(pose);
    cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    plot::write_png(options->output, bgr);
    log::info("wrote ", options->output, " (", frame.width, "x", frame.height, ", ", context.description(), ")");
    if (camera.depth) {
      cv::Mat depth(frame.height, frame.width, CV_32F, const_cast<float*>(frame.depth.data()));
      cv::Mat millimetres;
      depth.convertTo(millimetres, CV_16U, 1000.0);
      plot::write_png(options->depth_output, millimetres);
      log::info("wrote ", options->depth_output);
    }
  });
}

}  // namespace hernav::cli
