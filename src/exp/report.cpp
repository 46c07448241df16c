#include "hernav/exp/report.hpp"

#include <yaml-cpp/yaml.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <set>
#include <sstream>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/json_writer.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/core/statistics.hpp"
#include "hernav/plot/plot.hpp"
#include "hernav/exp/episode_report.hpp"
#include "hernav/task/measures.hpp"

namespace hernav::exp {
namespace {

namespace fs = std::filesystem;

// The figures of each configuration the report shows (written by `hernav eval` into eval-<set>/).
const std::vector<std::string> kFigures{"learning_curves", "loss", "steps", "trajectories", "actions"};

struct RunResult {
  fs::path file;
  std::string revision, experiment_digest, shard;  // who made it ("" in results older than shards)
  int seed = 0;
  double seconds = 0;
  int episodes = 0;
  std::int64_t train_steps = 0;  // environment steps of its training episodes (0 in older results)
  int train_scenes = 0;
  std::map<std::string, std::map<std::string, double>> evals;  // set -> metric -> value (NaN: null)
};

// One configuration under one set of rules, over its seeds.
struct Cell {
  const ExperimentEntry* entry = nullptr;
  std::string rules;
  std::vector<PlannedRun> runs;
  std::vector<RunResult> results;  // the finished runs

  const std::string& headline() const { return entry->evaluate.front(); }
  // Means over the finished runs; NaN when none finished (or, for steps, none recorded them).
  double minutes_per_run() const {
    double s = 0;
    for (const auto& r : results) s += r.seconds;
    return results.empty() ? NAN : s / 60.0 / double(results.size());
  }
  double steps_per_run() const {
    double steps = 0;
    for (const auto& r : results) steps += double(r.train_steps);
    return steps > 0 ? steps / double(results.size()) : NAN;
  }
  std::vector<double> values(const std::string& set, const std::string& metric) const {
    std::vector<double> v;
    for (const auto& r : results)
      if (auto s = r.evals.find(set); s != r.evals.end())
        if (auto m = s->second.find(metric); m != s->second.end() && std::isfinite(m->second)) v.push_back(m->second);
    return v;
  }
  // A rate of `set` pooled over the finished seeds' episodes, as its 95 % Wilson interval.
  Interval pooled(const std::string& set, const std::string& rate) const {
    double hits = 0, trials = 0;
    for (const auto& r : results)
      if (auto s = r.evals.find(set); s != r.evals.end()) {
        const auto n = s->second.find("episodes"), v = s->second.find(rate);
        if (n == s->second.end() || v == s->second.end() || !std::isfinite(v->second)) continue;
        hits += std::round(v->second * n->second);
        trials += n->second;
      }
    return wilson_interval(hits, trials);
  }
};

double mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0;
  for (const double x : v) s += x;
  return s / double(v.size());
}

// Sample standard deviation (0 for one value).
double spread(const std::vector<double>& v) {
  if (v.size() < 2) return v.empty() ? NAN : 0.0;
  const double m = mean(v);
  double s = 0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size() - 1));
}

std::string percent(double v) {
  if (!std::isfinite(v)) return "–";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f %%", 100 * v);
  return buffer;
}

// `v` with `decimals` places, or "–" where there is no number (a configuration not run yet).
std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "–";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

std::string percent_spread(const std::vector<double>& v) {
  if (v.empty()) return "not run";
  char buffer[64];
  if (v.size() == 1)
    std::snprintf(buffer, sizeof buffer, "%.0f %%", 100 * v[0]);
  else
    std::snprintf(buffer, sizeof buffer, "%.1f ± %.1f %%", 100 * mean(v), 100 * spread(v));
  return buffer;
}

// "95.0 ± 1.2 % (93.1–96.4)": the mean ± sd over seeds, then the pooled 95 % Wilson interval.
std::string rate_cell(const Cell& c, const std::string& set, const std::string& rate) {
  const auto v = c.values(set, rate);
  if (v.empty()) return "not run";
  const Interval ci = c.pooled(set, rate);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, " (%.1f–%.1f)", 100 * ci.low, 100 * ci.high);
  return percent_spread(v) + (std::isfinite(ci.low) ? buffer : "");
}

std::string duration(double seconds) {
  const long s = std::lround(seconds);
  if (s < 60) return cat(s, " s");
  if (s < 3600) return cat(s / 60, " min ", s % 60, " s");
  return cat(s / 3600, " h ", (s % 3600) / 60, " min");
}

RunResult read_result(const fs::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());  // JSON is YAML
  } catch (const YAML::Exception& e) {
    fail(file.string(), ": cannot read the run's result: ", e.what());
  }
  RunResult r;
  r.file = file;
  r.revision = root["revision"].as<std::string>("");
  r.experiment_digest = root["experiment_digest"].as<std::string>("");
  r.shard = root["shard"].as<std::string>("");
  r.seed = root["seed"].as<int>(0);
  r.seconds = root["seconds"].as<double>(0);
  r.episodes = root["episodes"].as<int>(0);
  r.train_steps = root["train_steps"].as<std::int64_t>(0);
  r.train_scenes = root["train_scenes"].as<int>(0);
  for (const auto& set : root["evals"]) {
    auto& metrics = r.evals[set.first.as<std::string>()];
    for (const auto& m : set.second)
      if (m.second.IsScalar() || m.second.IsNull())  // lists (action counts) are not aggregated
        metrics[m.first.as<std::string>()] = m.second.IsScalar() ? m.second.as<double>(NAN) : NAN;
  }
  return r;
}

std::vector<Cell> gather(const ExperimentConfig& e, const std::vector<PlannedRun>& runs) {
  std::vector<Cell> cells;
  for (const auto& run : runs) {
    const ExperimentEntry* entry = &e.configs[run.entry];
    if (cells.empty() || cells.back().entry != entry || cells.back().rules != run.rules)
      cells.push_back({entry, run.rules, {}, {}});
    cells.back().runs.push_back(run);
    if (fs::exists(result_file(run))) cells.back().results.push_back(read_result(result_file(run)));
  }
  return cells;
}

// A report over shards merges runs of one experiment file and one revision (shards.json, written
// by the first shard), or it would put two experiments into one table.
void check_shards_match(const std::vector<Cell>& cells, const fs::path& root) {
  const auto plan = read_shard_plan(root);
  if (!plan) return;
  const std::string& digest = plan->experiment_digest;
  const std::string& revision = plan->revision;
  for (const auto& c : cells)
    for (const auto& r : c.results) {
      const std::string run = fs::relative(r.file.parent_path(), root).string();
      if (r.experiment_digest != digest)
        fail("report: ", run, " was run from another experiment file, base preset or --set keys (digest '",
             r.experiment_digest, "', the shards' '", digest, "'); remove that run's folder to run it again");
      if (r.revision != revision)
        fail("report: ", run, " was run by hernav revision '", r.revision, "', the shards by '", revision,
             "'; remove that run's folder to run it again with the shards' build");
    }
}

const Cell* find_cell(const std::vector<Cell>& cells, const ExperimentEntry& entry, const std::string& rules) {
  for (const auto& c : cells)
    if (c.entry == &entry && c.rules == rules) return &c;
  return nullptr;
}

// The calls of the command (calls.csv): their summed wall time, and the time from the first
// call's start to the last one's end (smaller than the sum when calls ran side by side).
struct RunTime {
  int calls = 0;
  double summed_s = 0;
  double elapsed_s = 0;
};

RunTime run_time(const fs::path& root) {
  RunTime t;
  const fs::path file = root / "calls.csv";
  if (!fs::exists(file)) return t;
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);  // header
  double first = INFINITY, last = -INFINITY;
  while (std::getline(in, line)) {
    const auto a = line.find(','), b = line.find(',', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const double started = std::atof(line.substr(0, a).c_str());
    const double seconds = std::atof(line.substr(a + 1, b - a - 1).c_str());
    t.summed_s += seconds;
    first = std::min(first, started);
    last = std::max(last, started + seconds);
    ++t.calls;
  }
  if (t.calls > 0) t.elapsed_s = last - first;
  return t;
}

// The finished runs' own seconds, summed (each run's every call: run_clock.hpp).
double runs_seconds(const std::vector<Cell>& cells) {
  double seconds = 0;
  for (const auto& c : cells)
    for (const auto& r : c.results) seconds += r.seconds;
  return seconds;
}

// The revisions that ran the finished runs, sorted; a report written later by another binary
// names them beside its own.
std::vector<std::string> run_revisions(const std::vector<Cell>& cells) {
  std::set<std::string> revisions;
  for (const auto& c : cells)
    for (const auto& r : c.results)
      if (!r.revision.empty()) revisions.insert(r.revision);
  return {revisions.begin(), revisions.end()};
}

// (episode, greedy success) of a run's eval.csv.
std::vector<std::pair<double, double>> eval_curve(const fs::path& folder) {
  std::vector<std::pair<double, double>> curve;
  const fs::path file = RunFiles(folder).eval_log();
  if (!fs::exists(file)) return curve;
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto a = line.find(','), b = line.find(',', a + 1);
    if (a == std::string::npos) continue;
    curve.emplace_back(std::atof(line.substr(0, a).c_str()), std::atof(line.substr(a + 1, b - a - 1).c_str()));
  }
  return curve;
}

JsonObject cell_json(const Cell& c) {
  const ExperimentEntry& e = *c.entry;
  const auto headline = c.values(c.headline(), "success_rate");
  // The metrics task::for_each_metric marks for a summary over seeds.
  static const std::vector<std::string> summarised = task::summarised_metrics();
  JsonObject means, spreads, intervals;
  for (const auto& set : e.evaluate) {
    JsonObject m, s, ci;
    for (const auto& key : summarised) {
      const auto v = c.values(set, key);
      m.add(key, mean(v));
      s.add(key, spread(v));
    }
    task::for_each_rate(task::EvalMetrics{}, [&](const char* rate, double, const Interval&) {
      const Interval pooled = c.pooled(set, rate);
      ci.add(rate, std::vector<double>{pooled.low, pooled.high});
    });
    means.add(set, m);
    spreads.add(set, s);
    intervals.add(set, ci);
  }
  const Interval headline_ci = c.pooled(c.headline(), "success_rate");
  JsonArray runs({.open = "\n      ", .separator = ",\n      ", .close = ""});
  for (const auto& r : c.results) {
    JsonObject evals;
    for (const auto& [set, metrics] : r.evals) {
      JsonObject m;
      for (const auto& [key, value] : metrics) m.add(key, value);
      evals.add(set, m);
    }
    runs.add(JsonObject()
                 .add("seed", r.seed)
                 .add("episodes", r.episodes)
                 .add("train_steps", r.train_steps)
                 .add("train_scenes", r.train_scenes)
                 .add("seconds", r.seconds)
                 .add("evals", evals));
  }
  // One configuration over several lines of results.json: names, headline, mean, std, then a run per line.
  JsonObject cell;
  cell.add("name", e.name)
      .add("rules", c.rules)
      .add("group", config::name_of(e.group))
      .add("row", e.row)
      .add("description", e.description)
      .add("train_scenes", config::name_of(e.train_scenes))
      .add("train_rooms", e.train_rooms)
      .add("curve", e.curve)
      .break_line("     ")
      .add("headline_set", c.headline())
      .add("headline_success_mean", mean(headline))
      .add("headline_success_std", spread(headline))
      .add("headline_success_ci95", std::vector<double>{headline_ci.low, headline_ci.high})
      .add("seeds_planned", c.runs.size())
      .add("seeds_finished", c.results.size());
  if (e.thesis_success >= 0) cell.add("thesis_success", e.thesis_success);
  else cell.add_null("thesis_success");
  if (e.target >= 0) cell.add("target", e.target);
  else cell.add_null("target");
  if (e.target >= 0 && c.rules == "hernav" && !headline.empty()) cell.add("target_met", mean(headline) >= e.target);
  else cell.add_null("target_met");
  cell.break_line("     ").add("mean", means);
  cell.break_line("     ").add("std", spreads);
  cell.break_line("     ").add("pooled_ci95", intervals);
  cell.break_line("     ").add("runs", runs);
  return cell;
}

std::string verdict(const Cell* c) {
  if (!c || c->entry->target < 0) return "";
  const auto v = c->values(c->headline(), "success_rate");
  if (v.empty()) return "not run";
  const double m = mean(v);
  if (m >= c->entry->target) return "met";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "missed by %.1f points", 100 * (c->entry->target - m));
  return buffer;
}

// A figure copied into the report, re-encoded at full compression: the report folder is meant to
// be committed.
void copy_figure(const fs::path& from, const fs::path& to) {
  const cv::Mat image = cv::imread(from.string(), cv::IMREAD_COLOR);
  if (image.empty()) fail(from.string(), ": cannot read the figure");
  plot::write_png(to, image);
}

// Copies the first finished seed's figures into the report, returning their report-relative paths.
std::vector<std::string> copy_figures(const Cell& c, const fs::path& report) {
  std::vector<std::string> copied;
  for (const auto& run : c.runs) {
    if (!fs::exists(result_file(run))) continue;
    const fs::path from = run.folder / ("eval-" + c.headline());
    const fs::path to_dir = report / "figures" / (c.entry->name + "-" + c.rules);
    make_directories(to_dir);
    for (const auto& f : kFigures) {
      const fs::path png = from / (f + ".png");
      if (!fs::exists(png)) continue;
      copy_figure(png, to_dir / png.filename());
      copied.push_back((fs::path("figures") / to_dir.filename() / png.filename()).string());
    }
    break;
  }
  return copied;
}

void plot_ablation(const std::vector<Cell>& cells, const fs::path& png) {
  plot::LinePlot plot;
  plot.title = "HER ablation: greedy success over training (mean over seeds)";
  plot.x_label = "episode";
  plot.y_label = "greedy success";
  plot.y_min = 0;
  plot.y_max = 1;
  for (const auto& c : cells) {
    if (c.entry->group != ReportGroup::her_ablation) continue;
    std::map<double, std::vector<double>> by_episode;
    for (const auto& run : c.runs)
      if (fs::exists(result_file(run)))
        for (const auto& [episode, success] : eval_curve(run.folder)) by_episode[episode].push_back(success);
    plot::Series s;
    s.name = c.entry->name + " (" + c.rules + ")";
    s.color = plot::palette(static_cast<int>(plot.series.size()));
    for (const auto& [episode, values] : by_episode) s.x.push_back(episode), s.y.push_back(mean(values));
    if (!s.x.empty()) plot.series.push_back(std::move(s));
  }
  if (!plot.series.empty()) plot.save(png);
}

// Success on unseen rooms against the number of training rooms: one line per curve, rules and
// evaluation set, the pooled 95 % Wilson interval as whiskers.
void plot_generalisation(const std::vector<Cell>& cells, const fs::path& png) {
  plot::LinePlot plot;
  plot.title = "Greedy success on unseen rooms against training rooms";
  plot.x_label = "generated training rooms (log scale)";
  plot.y_label = "greedy success (95 % interval)";
  plot.log_x = true;
  plot.y_min = 0;
  plot.y_max = 1;
  struct Point {
    double rooms, success, low, high;
  };
  std::map<std::string, std::vector<Point>> lines;  // "curve (rules) on set" -> its points
  std::vector<std::string> order;
  for (const auto& c : cells) {
    if (c.entry->curve.empty() || c.results.empty()) continue;
    for (const auto& set : c.entry->evaluate) {
      if (set != "test" && set != "bundled") continue;
      const auto v = c.values(set, "success_rate");
      if (v.empty()) continue;
      const std::string name = c.entry->curve + " (" + c.rules + ") on " + set;
      if (!lines.count(name)) order.push_back(name);
      const Interval ci = c.pooled(set, "success_rate");
      lines[name].push_back({double(c.entry->train_rooms), mean(v), ci.low, ci.high});
    }
  }
  for (const auto& name : order) {
    auto& points = lines[name];
    std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.rooms < b.rooms; });
    plot::Series line;
    for (const auto& p : points)
      line.x.push_back(p.rooms), line.y.push_back(p.success), line.low.push_back(p.low), line.high.push_back(p.high);
    line.name = name;
    line.color = plot::palette(static_cast<int>(plot.series.size()));
    plot.series.push_back(std::move(line));
  }
  if (!plot.series.empty()) plot.save(png);
}

std::string markdown(const ExperimentConfig& e, const std::vector<Cell>& cells, const fs::path& root,
                     const fs::path& report, const ExperimentOptions& options, const RunTime& time, int finished,
                     int planned) {
  std::ostringstream md;
  md << "# hernav experiment report\n\n";
  if (!e.notes.empty()) md << e.notes << "\n\n";
  md << "- Command: `" << options.command_line << "`\n";
  md << "- Source revision: `" << options.revision << "`";
  if (const auto revisions = run_revisions(cells);
      !revisions.empty() && !(revisions.size() == 1 && revisions[0] == options.revision)) {
    md << " (this report); the runs':";
    for (const auto& r : revisions) md << " `" << r << "`";
  }
  md << "\n";
  md << "- Base preset: `" << fs::path(e.base.value).filename().string() << "`";
  if (!e.shared.empty()) {
    md << ", with";
    for (const auto& k : e.shared) md << " `" << k << "`";
  }
  md << "\n- Seeds per configuration: " << e.seeds << "; runs finished: " << finished << " of " << planned << "\n";
  // calls.csv gets a call's line when the call ends, so calls that were killed have none.
  if (time.calls == 0)
    md << "- Run time of the command: no call has ended yet (calls.csv holds a call once it ends, so killed calls are "
          "not in it)\n";
  else
    md << "- Run time: " << duration(time.summed_s) << " summed over " << time.calls
       << " call(s) of the command that ended (killed calls are not counted); " << duration(time.elapsed_s)
       << " from the first call's start to the last one's end\n";
  md << "- The finished runs' own time: " << duration(runs_seconds(cells))
     << " summed (each run's every call, evaluation included; a killed call up to the last file it wrote)\n";
  // The rule sets the configurations run under, each with its keys.
  md << "- Rules:";
  const char* separator = " ";
  for (const auto& [name, keys] : {std::pair{"thesis", &e.rules.thesis}, std::pair{"hernav", &e.rules.hernav}}) {
    if (std::none_of(cells.begin(), cells.end(), [&](const Cell& c) { return c.rules == name; })) continue;
    md << separator << "**" << name << "** =";
    for (const auto& k : *keys) md << " `" << k << "`";
    separator = "; ";
  }
  md << ". Evaluation always follows the thesis's protocol: greedy episodes, a collision fails the episode.\n\n";

  const auto section = [&](const std::string& group) {
    std::vector<const ExperimentEntry*> entries;
    for (const auto& entry : e.configs)
      if (config::name_of(entry.group) == group) entries.push_back(&entry);
    return entries;
  };

  if (const auto table = section("table"); !table.empty()) {
    md << "## Table A.4: validation success\n\n"
       << "Success on each configuration's first evaluation set (validation: goals in the held-out blocks of "
          "the rooms it trained on, task.goal_split; train: its training goals; test: rooms never seen) over "
          "the greedy evaluation episodes: mean ± sample standard deviation over seeds, and in parentheses the "
          "95 % Wilson interval of the success rate pooled over the seeds' episodes.\n\n"
       << "| row | configuration | thesis | hernav, thesis rules | hernav, hernav rules | target (hernav rules) |\n"
       << "|---|---|---|---|---|---|\n";
    for (const auto* entry : table) {
      const Cell* t = find_cell(cells, *entry, "thesis");
      const Cell* h = find_cell(cells, *entry, "hernav");
      md << "| " << entry->row << " | " << entry->name << (entry->description.empty() ? "" : ": " + entry->description)
         << " | " << (entry->thesis_success >= 0 ? percent(entry->thesis_success) : "–") << " | "
         << (t ? rate_cell(*t, t->headline(), "success_rate") : "–") << " | "
         << (h ? rate_cell(*h, h->headline(), "success_rate") : "–") << " | "
         << (entry->target >= 0 ? "≥ " + percent(entry->target) + " " + verdict(h) : "–") << " |\n";
    }
    md << "\n";
  }

  md << "## Every metric\n\nMeans over seeds on each configuration's first evaluation set.\n\n"
     << "| configuration | rules | set | seeds | success | collisions | time-outs | SPL | F1 | steps of successes | "
        "minutes per run |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : cells) {
    md << "| " << c.entry->name << " | " << c.rules << " | " << c.headline() << " | " << c.results.size() << "/"
       << c.runs.size() << " | " << percent(mean(c.values(c.headline(), "success_rate"))) << " | "
       << percent(mean(c.values(c.headline(), "collision_rate"))) << " | "
       << percent(mean(c.values(c.headline(), "timeout_rate"))) << " | "
       << fixed(mean(c.values(c.headline(), "spl")), 2) << " | " << fixed(mean(c.values(c.headline(), "f1")), 2)
       << " | " << fixed(mean(c.values(c.headline(), "mean_steps_success")), 1) << " | "
       << fixed(c.minutes_per_run(), 1) << " |\n";
  }
  md << "\n";

  if (const auto ablation = section("her-ablation"); !ablation.empty()) {
    md << "## HER ablation\n\n";
    if (fs::exists(report / "her_ablation.png")) md << "![HER ablation](her_ablation.png)\n\n";
    md << "| configuration | rules | final greedy success |\n|---|---|---|\n";
    for (const auto* entry : ablation)
      for (const auto& rules : entry->rules)
        if (const Cell* c = find_cell(cells, *entry, rules))
          md << "| " << entry->name << (entry->description.empty() ? "" : ": " + entry->description) << " | " << rules
             << " | " << rate_cell(*c, c->headline(), "success_rate") << " |\n";
    md << "\n";
  }

  // Every configuration evaluated on unseen rooms (test, bundled).
  std::vector<const Cell*> tested;
  bool any_bundled = false;
  for (const auto& c : cells) {
    const auto& sets = c.entry->evaluate;
    const bool test = std::find(sets.begin(), sets.end(), "test") != sets.end();
    const bool bundled = std::find(sets.begin(), sets.end(), "bundled") != sets.end();
    if (test || bundled) tested.push_back(&c);
    any_bundled = any_bundled || bundled;
  }
  if (!tested.empty()) {
    md << "## Generalisation to unseen scenes\n\n"
       << "Greedy success on rooms the agent never trained in. test: the dataset's test rooms, never seen "
          "by the agent or the autoencoder; bundled: the four hand-made rooms of scenes/, which the room "
          "generator never made. Both are evaluated as they are (no sim.randomize). The thesis's single-scene "
          "agent reached 2 % (1 success in 50). Training cost: the rooms, the environment steps (frames) of the "
          "training episodes and the minutes per run here, evaluation included.\n\n";
    if (fs::exists(report / "generalisation.png")) md << "![Success against training rooms](generalisation.png)\n\n";
    md << "| configuration | rules | training rooms | test success | test SPL | test collisions |"
       << (any_bundled ? " bundled success | bundled collisions |" : "") << " steps per run | minutes per run | target |\n"
       << "|---|---|---|---|---|---|" << (any_bundled ? "---|---|" : "") << "---|---|---|\n";
    for (const Cell* c : tested) {
      // A run not made yet shows its planned rooms and dashes, not 0 and nan.
      const int scenes = c->results.empty() ? c->entry->train_rooms : c->results.front().train_scenes;
      const bool headline = c->headline() == "test" || c->headline() == "bundled";
      md << "| " << c->entry->name << " | " << c->rules << " | " << (scenes > 0 ? std::to_string(scenes) : "–") << " | "
         << rate_cell(*c, "test", "success_rate") << " | " << fixed(mean(c->values("test", "spl")), 2) << " | "
         << percent(mean(c->values("test", "collision_rate"))) << " | ";
      if (any_bundled)
        md << rate_cell(*c, "bundled", "success_rate") << " | " << percent(mean(c->values("bundled", "collision_rate")))
           << " | ";
      md << fixed(c->steps_per_run(), 0) << " | " << fixed(c->minutes_per_run(), 1) << " | "
         << (headline && c->entry->target >= 0 ? "≥ " + percent(c->entry->target) + " " + verdict(c) : "–") << " |\n";
    }
    md << "\n";
  }

  md << "## Figures\n\nFrom each configuration's first finished seed: learning curves, loss, steps per evaluation "
        "episode, trajectories on the map and action usage.\n\n";
  for (const auto& c : cells) {
    const auto figures = copy_figures(c, report);
    if (figures.empty()) continue;
    md << "### " << c.entry->name << " (" << c.rules << " rules, " << c.headline() << ")\n\n";
    for (const auto& f : figures) md << "![" << fs::path(f).stem().string() << "](" << f << ") ";
    md << "\n\n";
  }
  const RunFiles shared(root / "shared");
  if (fs::exists(shared.ae_loss_png())) {
    make_directories(report / "figures" / "autoencoder");
    md << "### Shared autoencoder\n\n";
    for (const fs::path& file : {shared.ae_loss_png(), shared.reconstructions("train"),
                                 shared.reconstructions("validation"), shared.reconstructions("test")})
      if (fs::exists(file)) {
        const std::string f = file.filename().string();
        copy_figure(file, report / "figures" / "autoencoder" / f);
        md << "![" << f << "](figures/autoencoder/" << f << ") ";
      }
    md << "\n";
  }
  return md.str();
}

}  // namespace

fs::path write_report(const ExperimentConfig& e, const std::vector<PlannedRun>& runs, const fs::path& root,
                      const ExperimentOptions& options) {
  const fs::path report = root / "report";
  make_directories(report);
  const auto cells = gather(e, runs);
  check_shards_match(cells, root);
  const RunTime time = run_time(root);
  int finished = 0;
  for (const auto& c : cells) finished += static_cast<int>(c.results.size());

  plot_ablation(cells, report / "her_ablation.png");
  plot_generalisation(cells, report / "generalisation.png");
  JsonArray configs({.open = "\n    ", .separator = ",\n    ", .close = "\n  "});
  for (const auto& c : cells) configs.add(cell_json(c));
  char when[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  JsonObject results({.open = "\n  ", .separator = ",\n  ", .close = "\n"});
  results.add("command", options.command_line)
      .add("revision", options.revision)
      .add("written", when)
      .add("base", fs::path(e.base.value).filename().string())  // as report.md: no machine's folders
      .add("shared", e.shared)
      .add("seeds", e.seeds)
      .add("runs_planned", runs.size())
      .add("runs_finished", finished)
      .add("run_time_s", time.summed_s)
      .add("elapsed_s", time.elapsed_s)
      .add("calls", time.calls)
      .add("runs_time_s", runs_seconds(cells))
      .add("run_revisions", run_revisions(cells))
      .add("configs", configs);
  const EpisodeSetReport episode_sets = episode_set_report(e, runs);
  if (!episode_sets.markdown.empty()) results.add("episode_sets", episode_sets.cells);
  write_file_atomic(report / "results.json", results.str() + "\n");
  std::string md = markdown(e, cells, root, report, options, time, finished, static_cast<int>(runs.size()));
  // The sets played from episodes files come before the figures.
  const auto figures = md.find("## Figures");
  md.insert(figures == std::string::npos ? md.size() : figures, episode_sets.markdown);
  write_file_atomic(report / "report.md", md);
  return report;
}

}  // namespace hernav::exp
