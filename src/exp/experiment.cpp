#include "hernav/exp/experiment.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <optional>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "hernav/ae/frame_dataset.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/folder_lock.hpp"
#include "hernav/core/json_writer.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/progress.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/core/stop_request.hpp"
#include "hernav/exp/report.hpp"
#include "hernav/exp/run_clock.hpp"
#include "hernav/exp/training_rooms.hpp"
#include "hernav/pipeline/run_dir.hpp"
#include "hernav/pipeline/stages.hpp"
#include "hernav/task/episode_draw.hpp"
#include "hernav/task/episode_file.hpp"

namespace hernav::exp {
namespace {

using clock = std::chrono::steady_clock;

double unix_now() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

std::filesystem::path experiment_root(const ExperimentConfig& e) {
  return std::filesystem::absolute(e.run_dir).lexically_normal();
}

// The base preset with the shared keys: the dataset and autoencoder every run uses.
pipeline::Config shared_config(const ExperimentConfig& e, const std::filesystem::path& root) {
  pipeline::Config c = pipeline::load_config(e.base.value, e.shared);
  c.run_dir = (root / "shared").string();
  if (c.dataset.path.empty()) c.dataset.path = config::Path{(root / "shared" / "dataset").string()};
  return c;
}

std::vector<std::string> split_scenes(const std::filesystem::path& dataset, const std::string& split) {
  return ae::FrameDataset::load(ae::split_file(dataset, split)).scenes;
}

std::vector<config::Path> as_paths(const std::vector<std::string>& files) {
  std::vector<config::Path> paths;
  for (const auto& f : files) paths.push_back(config::Path{f});
  return paths;
}

// The four hand-made rooms of scenes/, one per category: the generator never made them.
std::vector<std::filesystem::path> bundled_scenes() {
  std::vector<std::filesystem::path> scenes;
  for (const char* room : {"kitchen", "living_room", "bedroom", "bathroom"})
    scenes.push_back(pipeline::data_dir() / "scenes" / room / "scene.yaml");
  return scenes;
}

std::filesystem::path episodes_file(const std::filesystem::path& root, const std::string& set) {
  return root / "shared" / ("episodes-" + set + ".json");
}

// The rooms of an episodes-file set: validation-rooms, test-rooms, bundled-rooms, development-rooms
// or hand-made-rooms.
std::vector<std::filesystem::path> room_set_scenes(const ExperimentConfig& e, const std::filesystem::path& root,
                                                   const std::string& set) {
  if (set == "bundled-rooms") return bundled_scenes();
  if (set == "hand-made-rooms" || set == "development-rooms") {
    std::vector<std::filesystem::path> scenes;
    for (const auto& s : set == "hand-made-rooms" ? e.room_sets.hand_made : e.room_sets.development)
      scenes.push_back(s.path());
    return scenes;
  }
  const std::string name = set.substr(0, set.find('-'));  // validation, test
  const RoomSetConfig& r = name == "validation" ? e.room_sets.validation : e.room_sets.test;
  GeneratedRoomsConfig rooms;
  rooms.seed = r.seed;
  rooms.categories = e.generated_rooms.categories;
  prepare_rooms(rooms, room_set_dir(root, name), r.rooms, (name + " rooms").c_str());
  return listed_rooms(room_set_dir(root, name), r.rooms);
}

// Every episodes-file set that a configuration evaluates gets its rooms and its episodes drawn
// once, under the shared config's grid and task rules; a file already there is kept (its rooms'
// CRC-32s are checked when it is played).
void prepare_episode_files(const ExperimentConfig& e, const pipeline::Config& shared, const std::filesystem::path& root) {
  std::vector<std::string> sets;
  for (const auto& entry : e.configs)
    for (const auto& s : entry.evaluate)
      if (episodes_file_set(s) && std::find(sets.begin(), sets.end(), s) == sets.end()) sets.push_back(s);
  for (const auto& set : sets) {
    const auto file = episodes_file(root, set);
    const auto scenes = room_set_scenes(e, root, set);
    if (is_file(file)) continue;
    sim::SimConfig sim = shared.sim;
    sim.scenes.clear();
    for (const auto& s : scenes) sim.scenes.push_back({s.string()});
    sim.pose_cache = false;
    const task::NavTask task(sim, shared.task);
    task::EpisodeDrawConfig draw;
    draw.per_room = e.room_sets.episodes.per_room;
    draw.bin_edges_m = e.room_sets.episodes.bin_edges_m;
    draw.seed = static_cast<std::uint64_t>(e.room_sets.episodes.seed);
    task::write_episode_file(file, task, task::draw_episode_set(task, draw), draw);
    log::info("experiment: ", set, ": ", task.scene_count() * draw.per_room, " episodes in ", file.string(), " (CRC-32 ",
              task::crc32_hex(file), ")");
  }
}

// Collects the dataset unless it is there, then trains (or resumes, or finds finished) the
// autoencoder. Shards started together take turns: the first prepares, the others wait for it.
void prepare_shared(const ExperimentConfig& e, const std::filesystem::path& root) {
  const FolderLock turn(root, "experiment (shared stage)", LockMode::wait, ".shared-stage.lock");
  const pipeline::Config c = shared_config(e, root);
  const auto run = pipeline::run_folder(c);
  const auto dataset = ae::dataset_dir(c.dataset, run);
  if (!std::filesystem::exists(ae::split_file(dataset, "train"))) {
    log::info("experiment: collecting the shared dataset into ", dataset.string());
    pipeline::collect(c);
  }
  log::info("experiment: shared autoencoder in ", run.string());
  pipeline::train_ae(c);
  int rooms = 0;
  for (const auto& entry : e.configs) rooms = std::max(rooms, entry.train_rooms);
  prepare_training_rooms(e.generated_rooms, root, rooms);
  prepare_episode_files(e, c, root);
}

// The agents' generated rooms must be neither the autoencoder's nor the test rooms, which the
// dataset's generator seed makes; nor may the room sets' rooms be the autoencoder's. The test
// set is evaluated only when the call opens it.
void check_room_seeds(const ExperimentConfig& e, const pipeline::Config& shared, const ExperimentOptions& options) {
  const auto& dataset = shared.dataset.generated;
  const bool generates = std::any_of(e.configs.begin(), e.configs.end(),
                                     [](const ExperimentEntry& c) { return c.train_scenes == TrainScenes::generated; });
  const bool dataset_generates = dataset.train_per_category + dataset.test_per_category > 0;
  if (generates && dataset_generates && e.generated_rooms.seed == dataset.seed)
    fail("experiment: generated_rooms.seed is ", e.generated_rooms.seed,
         ", the dataset's generator seed too: the agents would train on the test rooms; choose another seed");
  for (const auto& [name, set] : {std::pair{"validation", e.room_sets.validation}, std::pair{"test", e.room_sets.test}})
    if (dataset_generates && set.rooms > 0 && set.seed == dataset.seed)
      fail("experiment: room_sets.", name, ".seed is ", set.seed,
           ", the dataset's generator seed too: the autoencoder would have seen these rooms; choose another seed");
  if (!options.open_test_set)
    for (const auto& entry : e.configs)
      for (const auto& set : entry.evaluate)
        if (sealed_set(set) && !options.report_only && !options.shared_only)  // drawing its episodes opens nothing
          fail("experiment: ", entry.name, " evaluates ", set,
               ", the sealed test set: it is opened once, for the final claim (--open-test-set)");
}

// Environment steps of the run's training episodes (train.csv's steps column): the frames its
// agent trained on.
std::int64_t training_steps(const std::filesystem::path& folder) {
  const auto file = RunFiles(folder).train_log();
  if (!is_file(file)) return 0;
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);  // episode,return,steps,...
  std::int64_t steps = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string episode, ret, count;
    if (std::getline(fields, episode, ',') && std::getline(fields, ret, ',') && std::getline(fields, count, ','))
      steps += std::atoll(count.c_str());
  }
  return steps;
}

// The dataset's split scenes, read once per call and only when a configuration needs them.
class SharedScenes {
 public:
  explicit SharedScenes(std::filesystem::path dataset) : dataset_(std::move(dataset)) {}
  const std::vector<std::string>& get(const std::string& split) {
    auto& cached = split == "train" ? train_ : test_;
    if (!cached) cached = split_scenes(dataset_, split);
    return *cached;
  }

 private:
  std::filesystem::path dataset_;
  std::optional<std::vector<std::string>> train_, test_;
};

// Trains one run (resuming it when it was interrupted), evaluates it on each of its sets and
// writes result.json last, so a run with a result is complete.
void execute_run(const ExperimentConfig& e, const PlannedRun& run, pipeline::Config c, SharedScenes& scenes,
                 const ExperimentOptions& options) {
  const ExperimentEntry& entry = e.configs[run.entry];
  if (entry.train_scenes == TrainScenes::dataset) c.sim.scenes = as_paths(scenes.get("train"));
  if (entry.train_scenes == TrainScenes::generated) {
    c.sim.scenes.clear();
    for (const auto& room : training_rooms(experiment_root(e), entry.train_rooms))
      c.sim.scenes.push_back(config::Path{room.string()});
  }
  const auto folder = pipeline::run_folder(c);
  begin_run_call(folder, unix_now());
  const auto trained = pipeline::train(c);

  JsonObject evals;
  for (const auto& set : entry.evaluate) {
    rl::EvalRequest request;
    pipeline::Config eval_config = c;
    if (episodes_file_set(set)) {  // rooms never trained on, the same episodes for every run
      request.episodes_file = episodes_file(experiment_root(e), set);
      eval_config.sim.pose_cache = false;
      eval_config.sim.randomize = sim::RandomizeConfig{};
    } else if (set == "test" || set == "bundled") {  // rooms never seen: every goal is new
      if (set == "test")
        for (const auto& s : scenes.get("test")) request.scenes.emplace_back(s);
      else
        request.scenes = bundled_scenes();
      request.goals = task::GoalSet::any;
      eval_config.sim.pose_cache = false;  // only the codes are kept; many scenes' frames would fill memory
      eval_config.sim.randomize = sim::RandomizeConfig{};  // the rooms as they are: randomisation is for training
    } else {
      for (const auto& s : c.sim.scenes) request.scenes.push_back(s.path());
      request.goals = set == "validation" ? task::GoalSet::validation : task::GoalSet::train;
    }
    request.output = folder / ("eval-" + set);
    const auto evaluated = pipeline::eval(eval_config, request);
    evals.add(set, task::metrics_object(evaluated.metrics)
                       .add("collisions_not_fatal", task::metrics_object(evaluated.metrics_collisions_not_fatal)));
    log::info("experiment: ", entry.name, " (", run.rules, ", seed ", run.seed, ") on ", set, ": success ",
              evaluated.metrics.success_rate, ", SPL ", evaluated.metrics.spl);
  }
  const double seconds = end_run_call(folder, unix_now());  // every call's work on this run
  const JsonObject result = JsonObject()
                                .add("name", entry.name)
                                .add("rules", run.rules)
                                .add("seed", run.seed)
                                .add("episodes", trained.episodes)
                                .add("train_steps", training_steps(folder))
                                .add("train_scenes", c.sim.scenes.size())
                                .add("seconds", seconds)
                                .add("revision", options.revision)
                                .add("experiment_digest", e.digest)
                                .add("shard", options.shard.active() ? options.shard.str() : "")
                                .add("evals", evals);
  write_file_atomic(result_file(run), result.str() + "\n");
}

// The experiment's own files (shards.json, calls.csv, the report), which every shard writes: one
// writer at a time.
FolderLock lock_experiment_files(const std::filesystem::path& root) {
  return FolderLock(root, "experiment", LockMode::wait, ".experiment-files.lock");
}

// One line per call in calls.csv, so the report can state the experiment's whole run time.
void record_call(const std::filesystem::path& root, std::time_t started, double seconds, int ran) {
  const auto lock = lock_experiment_files(root);
  const auto file = root / "calls.csv";
  std::string text = std::filesystem::exists(file) ? read_file(file) : "started_unix,seconds,runs_finished\n";
  text += cat(static_cast<long long>(started), ",", seconds, ",", ran, "\n");
  write_file_atomic(file, text);
}

// A shard joins the folder's split (recorded in shards.json by the first shard): the same count,
// experiment file and revision, or shards would overlap or mix two experiments.
void join_shard_plan(const ExperimentConfig& e, const ExperimentOptions& options, const std::filesystem::path& root) {
  const auto lock = lock_experiment_files(root);
  const std::string me = cat("experiment: --shard ", options.shard.str(), ": ");
  const auto plan = read_shard_plan(root);
  if (!plan) {
    const JsonObject json =
        JsonObject().add("count", options.shard.count).add("experiment_digest", e.digest).add("revision", options.revision);
    write_file_atomic(shard_plan_file(root), json.str() + "\n");
    return;
  }
  if (plan->count != options.shard.count)
    fail(me, root.string(), " is already split into ", plan->count, " shards (", shard_plan_file(root).filename().string(),
         "); shards of another count would overlap: use --shard I/", plan->count, " or another --run-dir");
  if (plan->experiment_digest != e.digest)
    fail(me, "the shards in ", root.string(), " run another experiment file, base preset or --set keys (digest ",
         plan->experiment_digest, ", this call ", e.digest, "); give every shard the same ones, or use another --run-dir");
  if (plan->revision != options.revision)
    fail(me, "the shards in ", root.string(), " run hernav revision ", plan->revision, ", this is ", options.revision,
         "; run every shard with one build, or use another --run-dir");
}

}  // namespace

std::string Shard::str() const { return cat(index, "/", count); }

std::filesystem::path shard_plan_file(const std::filesystem::path& root) { return root / "shards.json"; }

std::optional<ShardPlan> read_shard_plan(const std::filesystem::path& root) {
  const auto file = shard_plan_file(root);
  if (!std::filesystem::exists(file)) return std::nullopt;
  YAML::Node plan;
  try {
    plan = YAML::LoadFile(file.string());  // JSON is YAML
  } catch (const YAML::Exception& error) {
    fail(file.string(), ": cannot read the shard plan: ", error.what());
  }
  return ShardPlan{plan["count"].as<int>(0), plan["experiment_digest"].as<std::string>(""),
                   plan["revision"].as<std::string>("")};
}

Shard parse_shard(const std::string& spec) {
  const auto slash = spec.find('/');
  const auto number = [](const std::string& t) {
    if (t.empty() || t.size() > 6 || t.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(t);
  };
  const int index = slash == std::string::npos ? -1 : number(spec.substr(0, slash));
  const int count = slash == std::string::npos ? -1 : number(spec.substr(slash + 1));
  if (index < 0 || count < 0) fail("--shard ", spec, ": expected I/N, the I-th of N parts (e.g. --shard 1/4)");
  if (count < 1 || index < 1 || index > count) fail("--shard ", spec, ": I must be between 1 and N, and N at least 1");
  return {index, count};
}

std::vector<std::size_t> run_order(const std::vector<PlannedRun>& runs) {
  std::vector<std::size_t> order(runs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return runs[a].seed < runs[b].seed; });
  return order;
}

bool in_shard(std::size_t position, const Shard& shard) {
  return !shard.active() || position % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index - 1);
}

std::filesystem::path result_file(const PlannedRun& run) { return run.folder / "result.json"; }

std::vector<PlannedRun> plan_runs(const ExperimentConfig& e, const std::filesystem::path& root) {
  std::vector<PlannedRun> runs;
  for (std::size_t i = 0; i < e.configs.size(); ++i) {
    const ExperimentEntry& entry = e.configs[i];
    const int seeds = entry.seeds > 0 ? entry.seeds : e.seeds;
    for (const auto& rules : entry.rules)
      for (int seed = 1; seed <= seeds; ++seed)
        runs.push_back({i, rules, seed, root / "runs" / entry.name / rules / cat("seed-", seed)});
  }
  return runs;
}

pipeline::Config run_config(const ExperimentConfig& e, const PlannedRun& run, const std::filesystem::path& root) {
  const ExperimentEntry& entry = e.configs[run.entry];
  std::vector<std::string> keys = e.shared;
  const auto& rules = run.rules == "thesis" ? e.rules.thesis : e.rules.hernav;
  keys.insert(keys.end(), rules.begin(), rules.end());
  keys.insert(keys.end(), entry.set.begin(), entry.set.end());
  keys.push_back(cat("seed=", run.seed));
  pipeline::Config c;
  try {
    c = pipeline::load_config(e.base.value, keys);
  } catch (const Error& error) {
    fail("experiment: configuration '", entry.name, "' (", run.rules, " rules): ", error.what());
  }
  const pipeline::Config shared = shared_config(e, root);
  c.run_dir = run.folder.string();
  c.dataset.path = shared.dataset.path;
  c.rl.train.encoder = config::Path{RunFiles(shared.run_dir).ae_best().string()};
  // Every run encodes the same rooms with the same encoder: each room's codes once, for all.
  if (c.rl.train.latent_cache.empty()) c.rl.train.latent_cache = config::Path{(root / "shared" / "latent-cache").string()};
  return c;
}

ExperimentSummary run_experiment(const ExperimentConfig& e, const ExperimentOptions& options) {
  const auto began = clock::now();
  const std::time_t started = std::time(nullptr);
  const auto root = experiment_root(e);
  const auto runs = plan_runs(e, root);
  for (const auto& name : options.only) {
    bool known = false;
    for (const auto& entry : e.configs) known = known || entry.name == name;
    if (!known) fail("experiment: --only ", name, ": no configuration of that name");
  }
  // Every run's config is read (and so checked) now, before hours are spent on the first, and
  // kept: editing the preset while the experiment runs does not change this call's runs.
  std::vector<pipeline::Config> configs;
  for (const auto& run : runs) configs.push_back(run_config(e, run, root));
  check_room_seeds(e, shared_config(e, root), options);

  ExperimentSummary summary;
  summary.runs = static_cast<int>(runs.size());
  make_directories(root);
  // A whole call is the folder's only writer. Shards share the folder with one another (each run's
  // stages lock the run's own folder); report-only and shared-only calls work beside them.
  const Shard& shard = options.shard;
  const bool sharing = shard.active() || options.report_only || options.shared_only;
  const FolderLock lock(root, shard.active() ? "experiment --shard " + shard.str() : "experiment",
                        sharing ? LockMode::shared : LockMode::exclusive);
  std::optional<FolderLock> shard_lock;
  if (shard.active()) {
    shard_lock.emplace(root, "experiment --shard " + shard.str(), LockMode::exclusive,
                       cat(".shard-", shard.index, "-of-", shard.count, ".lock"));
    join_shard_plan(e, options, root);
  } else if (!options.report_only && !options.shared_only && std::filesystem::exists(shard_plan_file(root))) {
    fail("experiment: ", root.string(), " is split into shards (shards.json): run each with --shard I/N and merge with "
         "--report-only, or delete shards.json to run it whole");
  }
  const auto order = run_order(runs);
  const auto selected = [&](std::size_t position) {
    const auto& name = e.configs[runs[order[position]].entry].name;
    return in_shard(position, shard) &&
           (options.only.empty() || std::find(options.only.begin(), options.only.end(), name) != options.only.end());
  };
  if (options.shared_only) {
    prepare_shared(e, root);
    summary.seconds = std::chrono::duration<double>(clock::now() - began).count();
    return summary;
  }
  if (!options.report_only) {
    int ran = 0;
    try {
      prepare_shared(e, root);
      SharedScenes scenes(ae::dataset_dir(shared_config(e, root).dataset, root / "shared"));
      int mine = 0, done = 0;
      for (std::size_t p = 0; p < order.size(); ++p)
        if (selected(p)) {
          ++mine;
          done += std::filesystem::exists(result_file(runs[order[p]]));
        }
      Progress progress(shard.active() ? "experiment shard " + shard.str() : "experiment", mine, done);
      for (std::size_t p = 0; p < order.size(); ++p) {
        const std::size_t index = order[p];
        const PlannedRun& run = runs[index];
        if (!selected(p) || std::filesystem::exists(result_file(run))) continue;
        if (stop_requested()) throw_stopped("experiment: stopped between runs; the finished ones are kept");
        log::info("experiment: run ", done + 1, " of ", mine, shard.active() ? " in shard " + shard.str() : "", ": ",
                  e.configs[run.entry].name, ", ", run.rules, " rules, seed ", run.seed);
        execute_run(e, run, configs[index], scenes, options);
        ++ran;
        progress.update(++done);
      }
      progress.finish();
    } catch (...) {
      record_call(root, started, std::chrono::duration<double>(clock::now() - began).count(), ran);
      throw;
    }
    summary.ran_now = ran;
    record_call(root, started, std::chrono::duration<double>(clock::now() - began).count(), ran);
  }
  for (const auto& run : runs) summary.finished += std::filesystem::exists(result_file(run));
  // A shard merges the report only once every shard's runs are done; before that, --report-only does.
  if (!shard.active() || summary.finished == summary.runs) {
    const auto files = lock_experiment_files(root);
    summary.report_dir = write_report(e, runs, root, options);
  }
  summary.seconds = std::chrono::duration<double>(clock::now() - began).count();
  return summary;
}

}  // namespace hernav::exp
