// hernav._hernav: the C++ side of the Python package. Thin bindings over task.hpp, batch_env.hpp
// and policy.hpp; the Gymnasium classes in python/hernav/ build on these. Every hernav::Error
// arrives in Python as hernav.HernavError with the command line's one-line message.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstring>

#include "batch_env.hpp"
#include "hernav/core/error.hpp"
#include "hernav/pipeline/config.hpp"
#include "hernav/scenegen/scene_generator.hpp"
#include "hernav/sim/renderer.hpp"
#include "policy.hpp"
#include "task.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace hernav::python {
namespace {

template <class T>
using Array = nb::ndarray<T, nb::c_contig, nb::device::cpu>;

// A C-contiguous array's data after checking it holds `elements` values (the Python side made it).
template <class T>
T* checked(Array<T>& a, std::size_t elements, const char* what) {
  if (a.size() != elements) fail(what, ": expected ", elements, " values, got ", a.size());
  return a.data();
}

template <class T>
nb::ndarray<nb::numpy, T> owned_copy(const T* data, std::initializer_list<std::size_t> shape) {
  std::size_t n = 1;
  for (std::size_t s : shape) n *= s;
  T* copy = new T[n];
  std::memcpy(copy, data, n * sizeof(T));
  nb::capsule owner(copy, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  return nb::ndarray<nb::numpy, T>(copy, shape, owner);
}

nb::tuple xz(const Eigen::Vector2d& v) { return nb::make_tuple(v.x(), v.y()); }

void bind_task(nb::module_& m) {
  nb::class_<Task>(m, "Task")
      .def("__init__",
           [](Task* t, const std::string& config, const std::vector<std::string>& overrides,
              const std::string& latents_from, const std::string& codes) {
             Task::Codes how = Task::Codes::standardized;
             if (codes == "raw") how = Task::Codes::raw;
             else if (codes == "agent") how = Task::Codes::agent;
             else if (codes != "standardized") fail("codes: expected raw, standardized or agent, got '", codes, "'");
             nb::gil_scoped_release released;
             new (t) Task(config, overrides, latents_from, how);
           },
           "config"_a, "overrides"_a, "latents_from"_a = "", "codes"_a = "standardized")
      .def_prop_ro("action_count", &Task::action_count)
      .def_prop_ro("latent_size", &Task::latent_size)
      .def_prop_ro("has_latents", &Task::has_latents)
      .def_prop_ro("has_way", &Task::has_way)
      .def_prop_ro("latent_low", &Task::latent_low)
      .def_prop_ro("latent_high", &Task::latent_high)
      .def_prop_ro("width", [](const Task& t) { return t.config().sim.camera.width; })
      .def_prop_ro("height", [](const Task& t) { return t.config().sim.camera.height; })
      .def_prop_ro("depth", [](const Task& t) { return t.config().sim.camera.depth; })
      .def_prop_ro("max_steps", [](const Task& t) { return t.config().task.max_steps; })
      .def_prop_ro("pose_cache", [](const Task& t) { return t.config().sim.pose_cache; })
      .def_prop_ro("success_distance", [](const Task& t) { return t.rules().success_distance(); })
      .def_prop_ro("low", [](const Task& t) { return xz(t.low()); })
      .def_prop_ro("high", [](const Task& t) { return xz(t.high()); })
      .def_prop_ro("scenes",
                   [](const Task& t) {
                     std::vector<std::string> names;
                     for (const auto& w : t.worlds()) names.push_back(w->scene.file.string());
                     return names;
                   })
      .def("fill_pose_cache", &Task::fill_pose_cache, nb::call_guard<nb::gil_scoped_release>())
      .def_prop_ro("resolved_config", [](const Task& t) { return config::to_yaml(t.config()); })
      // Rewards of many transitions at once (HER relabelling): the task's rules, as the env's steps.
      .def(
          "rewards",
          [](const Task& t, Array<const std::int64_t> scene, Array<const double> from, Array<const double> to,
             Array<const double> goal, Array<const bool> collided) {
            const std::size_t n = collided.size();
            if (t.config().task.stop_action)
              fail("compute_reward: with task.stop_action a step's reward depends on its action, which "
                   "compute_reward is not given");
            if (scene.size() != n || from.size() != 2 * n || to.size() != 2 * n || goal.size() != 2 * n)
              fail("compute_reward: achieved_goal, desired_goal and the infos must describe the same transitions");
            std::vector<double> r(n);
            for (std::size_t i = 0; i < n; ++i) {
              const auto room = static_cast<int>(scene.data()[i]);
              if (room < 0 || room >= static_cast<int>(t.worlds().size()))
                fail("compute_reward: info scene ", room, " is not a scene of this env");
              r[i] = t.rules().reward(room, Eigen::Vector2d{from.data()[2 * i], from.data()[2 * i + 1]},
                                      Eigen::Vector2d{to.data()[2 * i], to.data()[2 * i + 1]},
                                      Eigen::Vector2d{goal.data()[2 * i], goal.data()[2 * i + 1]}, collided.data()[i]);
            }
            return owned_copy(r.data(), {n});
          },
          "scene"_a, "previous_achieved"_a, "achieved"_a, "desired"_a, "collided"_a);
}

void bind_task_env(nb::module_& m) {
  nb::class_<task::TaskStep>(m, "StepOutcome")
      .def_ro("reward", &task::TaskStep::reward)
      .def_ro("terminated", &task::TaskStep::terminated)
      .def_ro("truncated", &task::TaskStep::truncated)
      .def_ro("collided", &task::TaskStep::collided)
      .def_ro("reached", &task::TaskStep::reached);
  nb::class_<TaskEnv>(m, "TaskEnv")
      .def(nb::init<std::shared_ptr<Task>>(), "task"_a)
      .def("reset", &TaskEnv::reset, "seed"_a = nb::none(), "scene"_a = -1, "start_pose"_a = -1, "goal_cell"_a = -1,
           "goals"_a = "train", "previous_action"_a = -1)
      .def("step", &TaskEnv::step, "action"_a)
      .def_prop_ro("position", [](const TaskEnv& e) { return xz(e.state().agent.position); })
      .def_prop_ro("previous_position", [](const TaskEnv& e) { return xz(e.state().previous_position); })
      .def_prop_ro("goal", [](const TaskEnv& e) { return xz(e.state().goal); })
      .def_prop_ro("heading", [](const TaskEnv& e) { return e.state().agent.heading; })
      .def_prop_ro("pose", [](const TaskEnv& e) { return e.state().agent.pose; })
      .def_prop_ro("cell", [](const TaskEnv& e) { return e.state().agent.cell; })
      .def_prop_ro("goal_cell", [](const TaskEnv& e) { return e.state().goal_cell; })
      .def_prop_ro("scene", [](const TaskEnv& e) { return e.state().agent.scene; })
      .def_prop_ro("distance", [](const TaskEnv& e) { return e.state().distance; })
      .def_prop_ro("previous_action", [](const TaskEnv& e) { return e.state().previous_action; })
      .def_prop_ro("steps", [](const TaskEnv& e) { return e.state().steps; })
      .def_prop_ro("over", [](const TaskEnv& e) { return e.episodes().over(); })
      .def_prop_ro("shortest_path_m", [](const TaskEnv& e) { return e.episodes().record().episode.shortest_path_m; })
      // The frame: a copy, or with view=True a read-only view into the pose cache (it lives as long
      // as the env; without the cache the renderer's buffer is overwritten by the next frame, so
      // that is always a copy).
      .def(
          "rgb",
          [](TaskEnv& e, bool view) -> nb::object {
            const sim::FrameView f = e.frame();
            const std::initializer_list<std::size_t> shape{static_cast<std::size_t>(f.height),
                                                           static_cast<std::size_t>(f.width), 3};
            if (!view || !e.task().config().sim.pose_cache) return nb::cast(owned_copy(f.rgb, shape));
            return nb::cast(nb::ndarray<nb::numpy, const std::uint8_t>(f.rgb, shape, nb::find(&e)));
          },
          "view"_a = false)
      .def("depth",
           [](TaskEnv& e) {
             const sim::FrameView f = e.frame();
             if (!f.depth) fail("depth: this environment renders no depth (make it with depth=True)");
             return owned_copy(f.depth, {static_cast<std::size_t>(f.height), static_cast<std::size_t>(f.width)});
           })
      .def("latent", [](const TaskEnv& e) {
        return owned_copy(e.latent(), {static_cast<std::size_t>(const_cast<TaskEnv&>(e).task().latent_size())});
      })
      .def("way", [](const TaskEnv& e) {
        float way[task::kWayInputs];
        e.way(way);
        return owned_copy(way, {static_cast<std::size_t>(task::kWayInputs)});
      });
}

// The output arrays, by name; None leaves that output unwritten.
struct Outputs {
  std::optional<Array<std::uint8_t>> rgb;
  std::optional<Array<float>> depth, latent;
  std::optional<Array<double>> position, goal;
  std::optional<Array<std::int64_t>> previous_action;
  std::optional<Array<double>> reward, distance, shortest_path_m;
  std::optional<Array<bool>> terminated, truncated, success, collision, reset;
};

void bind_batch_env(nb::module_& m) {
  const auto to_output = [](BatchEnv& b, Outputs& o) {
    const auto n = static_cast<std::size_t>(b.count());
    const Task& t = b.env(0).task();
    const std::size_t pixels = static_cast<std::size_t>(t.config().sim.camera.width) *
                               static_cast<std::size_t>(t.config().sim.camera.height);
    BatchOutput out;
    if (o.rgb) out.rgb = checked(*o.rgb, n * pixels * 3, "rgb");
    if (o.depth) {
      if (!t.config().sim.camera.depth) fail("depth: this environment renders no depth (make it with depth=True)");
      out.depth = checked(*o.depth, n * pixels, "depth");
    }
    if (o.latent) {
      if (!t.has_latents()) fail("latent: this environment was made without latents_from (a run folder)");
      out.latent = checked(*o.latent, n * static_cast<std::size_t>(t.latent_size()), "latent");
    }
    if (o.position) out.position = checked(*o.position, 2 * n, "position");
    if (o.goal) out.goal = checked(*o.goal, 2 * n, "goal");
    if (o.previous_action) out.previous_action = checked(*o.previous_action, n, "previous_action");
    if (o.reward) out.reward = checked(*o.reward, n, "reward");
    if (o.distance) out.distance = checked(*o.distance, n, "distance");
    if (o.shortest_path_m) out.shortest_path_m = checked(*o.shortest_path_m, n, "shortest_path_m");
    if (o.terminated) out.terminated = checked(*o.terminated, n, "terminated");
    if (o.truncated) out.truncated = checked(*o.truncated, n, "truncated");
    if (o.success) out.success = checked(*o.success, n, "success");
    if (o.collision) out.collision = checked(*o.collision, n, "collision");
    if (o.reset) out.reset = checked(*o.reset, n, "reset");
    return out;
  };
  nb::class_<Outputs>(m, "BatchOutputs")
      .def(nb::init<>())
      .def_rw("rgb", &Outputs::rgb)
      .def_rw("depth", &Outputs::depth)
      .def_rw("latent", &Outputs::latent)
      .def_rw("position", &Outputs::position)
      .def_rw("goal", &Outputs::goal)
      .def_rw("previous_action", &Outputs::previous_action)
      .def_rw("reward", &Outputs::reward)
      .def_rw("distance", &Outputs::distance)
      .def_rw("shortest_path_m", &Outputs::shortest_path_m)
      .def_rw("terminated", &Outputs::terminated)
      .def_rw("truncated", &Outputs::truncated)
      .def_rw("success", &Outputs::success)
      .def_rw("collision", &Outputs::collision)
      .def_rw("reset", &Outputs::reset);
  nb::class_<BatchEnv>(m, "BatchEnv")
      .def(nb::init<std::shared_ptr<Task>, int>(), "task"_a, "count"_a)
      .def_prop_ro("count", &BatchEnv::count)
      .def("reset",
           [to_output](BatchEnv& b, std::optional<std::uint64_t> seed, Outputs& o) {
             const BatchOutput out = to_output(b, o);
             nb::gil_scoped_release release;
             b.reset(seed, out);
           },
           "seed"_a.none(), "outputs"_a)
      .def("step",
           [to_output](BatchEnv& b, Array<const std::int64_t> actions, Outputs& o) {
             if (actions.size() != static_cast<std::size_t>(b.count()))
               fail("step: expected ", b.count(), " actions (one per env), got ", actions.size());
             const BatchOutput out = to_output(b, o);
             nb::gil_scoped_release release;
             b.step(actions.data(), out);
           },
           "actions"_a, "outputs"_a)
      .def("env", &BatchEnv::env, nb::rv_policy::reference_internal, "index"_a);
}

void bind_trained(nb::module_& m) {
  nb::class_<Encoder>(m, "Encoder")
      .def(nb::init<const std::string&>(), "run_dir"_a)
      .def_prop_ro("latent_size", &Encoder::latent_size)
      .def_prop_ro("run_id", &Encoder::run_id)
      .def("encode", [](Encoder& e, Array<const std::uint8_t> frames) {
        if (frames.ndim() != 4 || frames.shape(3) != 3) fail("encode: expected frames of shape (N, H, W, 3), uint8");
        const auto n = static_cast<int>(frames.shape(0));
        std::vector<float> out(static_cast<std::size_t>(n) * static_cast<std::size_t>(e.latent_size()));
        {
          nb::gil_scoped_release release;
          e.encode(frames.data(), n, static_cast<int>(frames.shape(2)), static_cast<int>(frames.shape(1)), out.data());
        }
        return owned_copy(out.data(), {static_cast<std::size_t>(n), static_cast<std::size_t>(e.latent_size())});
      }, "frames"_a);
  nb::class_<Policy>(m, "Policy")
      .def(nb::init<const std::string&, const std::string&>(), "run_dir"_a, "checkpoint"_a = "")
      .def_prop_ro("action_count", &Policy::action_count)
      .def_prop_ro("latent_size", &Policy::latent_size)
      .def_prop_ro("sees_position", &Policy::sees_position)
      .def_prop_ro("sees_heading", &Policy::sees_heading)
      .def("begin_episode", &Policy::begin_episode, "previous_action"_a)
      .def_prop_ro("sees_depth", &Policy::sees_depth)
      .def("act",
           [](Policy& p, Array<const float> latent, std::pair<double, double> position, std::pair<double, double> goal,
              int heading, std::optional<Array<const float>> depth) {
             checked(latent, static_cast<std::size_t>(p.latent_size()), "latent");
             if (depth && depth->ndim() != 2) fail("act: expected a depth image of shape (H, W), float32");
             return p.act(latent.data(), {float(position.first), float(position.second)}, heading,
                          {float(goal.first), float(goal.second)}, depth ? depth->data() : nullptr,
                          depth ? static_cast<int>(depth->shape(1)) : 0, depth ? static_cast<int>(depth->shape(0)) : 0);
           }, "latent"_a, "position"_a, "goal"_a, "heading"_a = 0, "depth"_a = nb::none())
      .def("act_frame",
           [](Policy& p, Array<const std::uint8_t> rgb, std::pair<double, double> position, std::pair<double, double> goal,
              int heading, std::optional<Array<const float>> depth) {
             if (rgb.ndim() != 3 || rgb.shape(2) != 3) fail("act: expected an rgb frame of shape (H, W, 3), uint8");
             if (depth && (depth->ndim() != 2 || depth->shape(0) != rgb.shape(0) || depth->shape(1) != rgb.shape(1)))
               fail("act: expected a depth image of the frame's shape (H, W), float32");
             return p.act_frame(rgb.data(), static_cast<int>(rgb.shape(1)), static_cast<int>(rgb.shape(0)),
                                {float(position.first), float(position.second)}, heading,
                                {float(goal.first), float(goal.second)}, depth ? depth->data() : nullptr);
           }, "rgb"_a, "position"_a, "goal"_a, "heading"_a = 0, "depth"_a = nb::none())
      .def_prop_ro("q_values", [](const Policy& p) { return p.q_values(); });
}

}  // namespace
}  // namespace hernav::python

NB_MODULE(_hernav, m) {
  using namespace hernav;
  using namespace hernav::python;
  m.doc() = "hernav's C++ core: the navigation task, its batched form and a run's trained pieces";
  nb::exception<Error>(m, "HernavError", PyExc_ValueError);
  m.attr("depth_far_m") = sim::kFarPlane;
  m.def("data_dir", [] { return pipeline::data_dir().string(); });
  m.def("generate_room",
        [](const std::string& category, std::uint64_t seed, const std::string& out) {
          scenegen::GeneratorOptions options;
          options.category = category;
          options.seed = seed;
          options.out = out;
          options.flat = true;
          options.room_written = [] {};
          const auto written = scenegen::generate_scenes(options);
          return written.at(0).string();
        },
        "category"_a, "seed"_a, "out"_a);
  m.def("categories", [] { return scenegen::generator_categories(); });
  // The seed of evaluation episode k (rl/evaluation.hpp): hernav eval's episodes, replayable.
  m.def("stream_seed", &Rng::stream_seed, "seed"_a, "index"_a);
  bind_task(m);
  bind_task_env(m);
  bind_batch_env(m);
  bind_trained(m);
}
