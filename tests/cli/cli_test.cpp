// The hernav command line as a user meets it: exit codes, one-line errors, config show.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/hernav_command.hpp"

namespace {

using hernav::test::CommandRun;
using hernav::test::hernav;

std::string write_config(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("hernav_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

int count_lines(const std::string& text) {
  int n = 0;
  for (const char c : text) n += c == '\n';
  return n;
}

TEST(Cli, ConfigShowPrintsEveryKeyOfTheResolvedConfig) {
  const CommandRun run = hernav(std::string("config show ") + HERNAV_SOURCE_DIR + "/configs/default.yaml");
  EXPECT_EQ(run.exit_code, 0) << run.out;
  for (const char* key : {"run_dir:", "seed:", "threads:", "sim:", "grid_size: 0.18", "camera:", "fov_deg:",
                          "collision_ends_episode:", "scenes:", "ae:", "rl:", "dataset:"})
    EXPECT_NE(run.out.find(key), std::string::npos) << key << "\n" << run.out;
}

TEST(Cli, SetChangesAValue) {
  const CommandRun run = hernav("config show --set sim.grid_size=0.25 --set sim.camera.width=128");
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("grid_size: 0.25"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("width: 128"), std::string::npos) << run.out;
}

TEST(Cli, UnknownKeyIsOneLineWithFileLineKeyAndSuggestion) {
  const std::string file = write_config("unknown.yaml", "seed: 3\nsim:\n  grid_sise: 0.2\n");
  const CommandRun run = hernav("config show " + file);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(count_lines(run.out), 1) << run.out;
  EXPECT_NE(run.out.find("unknown.yaml:3: sim.grid_sise: unknown key (did you mean 'grid_size'?)"), std::string::npos)
      << run.out;
}

// The dataset's held-out rooms were `val_*` before they were named the test rooms: run folders of
// that time (their config.resolved.yaml) still load, and giving both names is one clear error.
TEST(Cli, TheOldNameOfTheTestRoomsReadsAsTheNewOne) {
  const std::string old_file = write_config("old_names.yaml", "dataset:\n  val_scenes: []\n  generated:\n    val_per_category: 3\n");
  const CommandRun old_run = hernav("config show " + old_file);
  EXPECT_EQ(old_run.exit_code, 0) << old_run.out;
  EXPECT_NE(old_run.out.find("test_per_category: 3"), std::string::npos) << old_run.out;
  EXPECT_EQ(old_run.out.find("val_per_category"), std::string::npos) << old_run.out;

  const std::string both = write_config("both_names.yaml", "dataset:\n  generated:\n    val_per_category: 3\n    test_per_category: 2\n");
  const CommandRun both_run = hernav("config show " + both);
  EXPECT_EQ(both_run.exit_code, 1);
  EXPECT_EQ(count_lines(both_run.out), 1) << both_run.out;
  EXPECT_NE(both_run.out.find("val_per_category: is the earlier name of 'test_per_category'"), std::string::npos)
      << both_run.out;
}

TEST(Cli, WrongTypeIsOneLineSayingWhatWasExpected) {
  const std::string file = write_config("type.yaml", "sim:\n  camera:\n    width: wide\n");
  const CommandRun run = hernav("config show " + file);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(count_lines(run.out), 1) << run.out;
  EXPECT_NE(run.out.find("type.yaml:3: sim.camera.width: expected an integer, got 'wide'"), std::string::npos) << run.out;
}

TEST(Cli, OutOfRangeIsOneLineWithTheRange) {
  const std::string file = write_config("range.yaml", "sim:\n  max_steps: 0\n");
  const CommandRun run = hernav("config show " + file);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(count_lines(run.out), 1) << run.out;
  EXPECT_NE(run.out.find("range.yaml:2: task.max_steps: expected a value in [1, 1e+06], got 0"), std::string::npos)
      << run.out;
}

TEST(Cli, AbsurdResolutionIsRejected) {
  const CommandRun zero = hernav("config show --set sim.camera.width=0");
  EXPECT_EQ(zero.exit_code, 1);
  EXPECT_NE(zero.out.find("--set sim.camera.width: expected a value in [8, 4096], got 0"), std::string::npos) << zero.out;
  const CommandRun huge = hernav("config show --set sim.camera.height=100000");
  EXPECT_EQ(huge.exit_code, 1);
}

TEST(Cli, MissingConfigFileIsAnError) {
  const CommandRun run = hernav("config show /nonexistent/hernav.yaml");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("/nonexistent/hernav.yaml: config file not found"), std::string::npos) << run.out;
}

TEST(Cli, UnknownCommandAndOptionExitWithTwo) {
  EXPECT_EQ(hernav("fly").exit_code, 2);
  EXPECT_EQ(hernav("config show --no-such-option").exit_code, 2);
  EXPECT_EQ(hernav("").exit_code, 2);
}

TEST(Cli, HelpAndVersionSucceed) {
  const CommandRun help = hernav("--help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* command : {"config", "render", "map", "bench"})
    EXPECT_NE(help.out.find(command), std::string::npos) << command;
  EXPECT_EQ(hernav("render --help").exit_code, 0);
  const CommandRun version = hernav("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("hernav "), std::string::npos);
}

TEST(Cli, RenderAndMapWritePngs) {
  const auto dir = std::filesystem::temp_directory_path() / ("hernav_cli_png_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string scene = std::string(HERNAV_TEST_DATA) + "/small_room/scene.yaml";
  const CommandRun render = hernav("render " + scene + " --pose 0,0,2 --set sim.camera.width=80 -o " + (dir / "v.png").string());
  EXPECT_EQ(render.exit_code, 0) << render.out;
  EXPECT_GT(std::filesystem::file_size(dir / "v.png"), 100u);
  const CommandRun bad_pose = hernav("render " + scene + " --pose 0,0,7 -o " + (dir / "w.png").string());
  EXPECT_EQ(bad_pose.exit_code, 1);
  EXPECT_NE(bad_pose.out.find("heading must be 0, 1, 2 or 3"), std::string::npos) << bad_pose.out;
  for (const char* pose : {"1.0,nan,0", "inf,0,0"}) {
    const CommandRun not_a_number = hernav("render " + scene + " --pose " + pose + " -o " + (dir / "n.png").string());
    EXPECT_EQ(not_a_number.exit_code, 1) << pose << ": " << not_a_number.out;
    EXPECT_NE(not_a_number.out.find("must be finite numbers"), std::string::npos) << pose << ": " << not_a_number.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "n.png")) << pose;
  }
  const CommandRun map = hernav("map " + scene + " -o " + (dir / "m.png").string());
  EXPECT_EQ(map.exit_code, 0) << map.out;
  EXPECT_NE(map.out.find("99 reachable cells"), std::string::npos) << map.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, EpisodesWritesAFileThatEvalRefusesToMixWithScenes) {
  const auto dir = std::filesystem::temp_directory_path() / ("hernav_cli_episodes_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string scene = std::string(HERNAV_TEST_DATA) + "/small_room/scene.yaml";
  const auto file = (dir / "episodes.json").string();
  const CommandRun drawn = hernav("episodes --scene " + scene + " --per-room 6 --bins 0.5,1,1.5 --out " + file);
  EXPECT_EQ(drawn.exit_code, 0) << drawn.out;
  EXPECT_NE(drawn.out.find("6 episodes in 1 rooms, CRC-32 "), std::string::npos) << drawn.out;
  const CommandRun none = hernav("episodes --out " + (dir / "none.json").string());
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.out.find("give the rooms with --scene or --scene-list"), std::string::npos) << none.out;
  EXPECT_EQ(count_lines(none.out), 1) << none.out;
  const CommandRun far = hernav("episodes --scene " + scene + " --bins 40 --out " + (dir / "far.json").string());
  EXPECT_EQ(far.exit_code, 1);
  EXPECT_NE(far.out.find("at least 40 m apart"), std::string::npos) << far.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "far.json"));
  const CommandRun mixed = hernav("eval --episodes-file " + file + " --scene " + scene);
  EXPECT_EQ(mixed.exit_code, 2) << mixed.out;  // CLI11's usage error
  EXPECT_NE(mixed.out.find("excludes"), std::string::npos) << mixed.out;
  std::filesystem::remove_all(dir);
}

}  // namespace

namespace {

// Without bf16 instructions (oneDNN capped at AVX2, as on an older CPU) `auto` runs fp32 and
// says so, and asking for bf16 is one clear line, never an illegal instruction.
TEST(Cli, PrecisionFollowsTheCpu) {
  const std::string bench = "-q bench nn --json --res 32 --drqn-iters 2 --iters 1 --set precision=";
  const CommandRun automatic = hernav(bench + "auto", "ONEDNN_MAX_CPU_ISA=AVX2");
  EXPECT_EQ(automatic.exit_code, 0) << automatic.out;
  EXPECT_NE(automatic.out.find("\"precision\": \"fp32\""), std::string::npos) << automatic.out;
  EXPECT_EQ(automatic.out.find("\"cpu_isa\": \"avx512"), std::string::npos) << automatic.out;
  const CommandRun bf16 = hernav(bench + "bf16", "ONEDNN_MAX_CPU_ISA=AVX2");
  EXPECT_EQ(bf16.exit_code, 1);
  EXPECT_EQ(count_lines(bf16.out), 1) << bf16.out;
  EXPECT_EQ(bf16.out.rfind("hernav: error: precision: bf16 needs a CPU with AVX512-BF16 or AMX; this one runs ", 0), 0u)
      << bf16.out;
  const CommandRun fp32 = hernav(bench + "fp32");
  EXPECT_EQ(fp32.exit_code, 0) << fp32.out;
  EXPECT_NE(fp32.out.find("\"precision\": \"fp32\""), std::string::npos) << fp32.out;
  const CommandRun typo = hernav(bench + "bf17");
  EXPECT_EQ(typo.exit_code, 1);
  EXPECT_NE(typo.out.find("--set precision: expected one of {auto, fp32, bf16}, got 'bf17'"), std::string::npos)
      << typo.out;
}

// The convolutions' library: auto resolves per CPU class (oneDNN on AVX2, nn/precision.hpp) and
// says which it took; a name it does not know is one line.
TEST(Cli, ConvLibraryFollowsTheCpuClass) {
  const std::string bench = "-q bench nn --json --res 32 --drqn-iters 2 --iters 1 --precision fp32 --conv-library ";
  const CommandRun avx2 = hernav(bench + "auto", "ONEDNN_MAX_CPU_ISA=AVX2");
  EXPECT_EQ(avx2.exit_code, 0) << avx2.out;
  EXPECT_NE(avx2.out.find("\"conv_library\": \"onednn\""), std::string::npos) << avx2.out;
  const CommandRun eigen = hernav(bench + "eigen", "ONEDNN_MAX_CPU_ISA=AVX2");
  EXPECT_EQ(eigen.exit_code, 0) << eigen.out;
  EXPECT_NE(eigen.out.find("\"conv_library\": \"eigen\""), std::string::npos) << eigen.out;
  const CommandRun typo = hernav("-q bench nn --json --res 32 --set conv_library=mkl");
  EXPECT_EQ(typo.exit_code, 1);
  EXPECT_NE(typo.out.find("--set conv_library: expected one of {auto, eigen, onednn}, got 'mkl'"), std::string::npos)
      << typo.out;
}

}  // namespace
