#include "hernav/exp/episode_report.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "hernav/core/bootstrap.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/run_files.hpp"

namespace hernav::exp {
namespace {

namespace fs = std::filesystem;

// The columns of episodes.csv a report needs, one row per episode.
struct EpisodeRow {
  int scene = 0;
  bool success = false, collision = false, timeout = false, success_not_fatal = false;
  double spl = 0, spl_not_fatal = 0;
};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cell += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

std::vector<EpisodeRow> read_rows(const fs::path& csv) {
  std::istringstream in(read_file(csv));
  std::string line;
  std::getline(in, line);
  const auto header = split_csv_line(line);
  const auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) fail(csv.string(), ": no column '", name, "' (written by an older hernav eval?)");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t scene = column("scene"), outcome = column("outcome"), lenient = column("outcome_collisions_not_fatal"),
                    spl = column("spl"), spl_lenient = column("spl_collisions_not_fatal");
  std::vector<EpisodeRow> rows;
  while (std::getline(in, line)) {
    const auto cells = split_csv_line(line);
    if (cells.size() != header.size()) fail(csv.string(), ": a row of ", cells.size(), " cells under ", header.size(), " columns");
    EpisodeRow r;
    r.scene = std::stoi(cells[scene]);
    r.success = cells[outcome] == "success";
    r.collision = cells[outcome] == "collision";
    r.timeout = cells[outcome] == "timeout";
    r.success_not_fatal = cells[lenient] == "success";
    r.spl = std::stod(cells[spl]);
    r.spl_not_fatal = std::stod(cells[spl_lenient]);
    rows.push_back(r);
  }
  return rows;
}

// One configuration under one set of rules on one set: its finished seeds' episodes, by seed.
struct Arm {
  const ExperimentEntry* entry = nullptr;
  std::string rules;
  std::vector<int> seeds;
  std::vector<std::vector<EpisodeRow>> episodes;  // per seed, the same episodes file's rows
  int rooms() const {
    int n = 0;
    for (const auto& rows : episodes)
      for (const auto& r : rows) n = std::max(n, r.scene + 1);
    return n;
  }
};

using Measure = std::function<double(const EpisodeRow&)>;

ClusteredOutcomes clustered(const Arm& arm, std::size_t seeds, int rooms, const Measure& measure) {
  ClusteredOutcomes out(static_cast<int>(seeds), rooms);
  for (std::size_t s = 0; s < seeds; ++s)
    for (const auto& row : arm.episodes[s]) out.add(static_cast<int>(s), row.scene, measure(row));
  return out;
}

std::string percent_ci(const BootstrapEstimate& b) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << 100 * b.estimate << " % [" << 100 * b.ci.low << ", " << 100 * b.ci.high << "]";
  return s.str();
}

std::string signed_points(const BootstrapEstimate& b) {
  std::ostringstream s;
  s.setf(std::ios::fixed | std::ios::showpos);
  s.precision(1);
  s << 100 * b.estimate << " [" << 100 * b.ci.low << ", " << 100 * b.ci.high << "] points";
  return s.str();
}

std::string fixed2(double v) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << v;
  return s.str();
}

std::vector<Arm> arms_of(const ExperimentConfig& e, const std::vector<PlannedRun>& runs, const std::string& set) {
  std::vector<Arm> arms;
  for (const auto& entry : e.configs) {
    if (std::find(entry.evaluate.begin(), entry.evaluate.end(), set) == entry.evaluate.end()) continue;
    for (const auto& rules : entry.rules) {
      Arm arm{&entry, rules, {}, {}};
      for (const auto& run : runs) {
        if (&e.configs[run.entry] != &entry || run.rules != rules || !fs::exists(result_file(run))) continue;
        const fs::path csv = RunFiles::episode_table(run.folder / ("eval-" + set));
        if (!is_file(csv)) continue;
        arm.seeds.push_back(run.seed);
        arm.episodes.push_back(read_rows(csv));
      }
      if (!arm.seeds.empty()) arms.push_back(std::move(arm));
    }
  }
  return arms;
}

}  // namespace

EpisodeSetReport episode_set_report(const ExperimentConfig& e, const std::vector<PlannedRun>& runs) {
  EpisodeSetReport report{"", JsonArray(JsonLayout{"\n    ", ",\n    ", "\n  "})};
  std::vector<std::string> sets;
  for (const auto& entry : e.configs)
    for (const auto& s : entry.evaluate)
      if (episodes_file_set(s) && std::find(sets.begin(), sets.end(), s) == sets.end()) sets.push_back(s);
  std::ostringstream md;
  for (const auto& set : sets) {
    const std::vector<Arm> arms = arms_of(e, runs, set);
    if (arms.empty()) continue;
    const Arm& baseline = arms.front();
    const int rooms = baseline.rooms();
    md << "## " << set << ": rates over rooms and seeds\n\n"
       << "Every run plays the same " << baseline.episodes.front().size() << " episodes in " << rooms
       << " rooms (shared/episodes-" << set << ".json). Intervals: 95 %, two-level bootstrap (rooms, then seeds; "
       << "docs/task.md). Δ: the paired difference in success (thesis's rule) to " << baseline.entry->name << " ("
       << baseline.rules << " rules), seed k against seed k" << (sealed_set(set) ? ". **The sealed test set.**" : ".")
       << "\n\n| configuration | rules | seeds | success (a collision fails) | success (collisions not fatal) | SPL | SPL "
          "(not fatal) | collisions | time-outs | Δ success |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Arm& arm : arms) {
      const std::size_t seeds = arm.seeds.size();
      const auto estimate = [&](const Measure& m) { return two_level_bootstrap(clustered(arm, seeds, rooms, m)); };
      const auto success = estimate([](const EpisodeRow& r) { return r.success ? 1.0 : 0.0; });
      const auto lenient = estimate([](const EpisodeRow& r) { return r.success_not_fatal ? 1.0 : 0.0; });
      const auto spl = estimate([](const EpisodeRow& r) { return r.spl; });
      const auto spl_lenient = estimate([](const EpisodeRow& r) { return r.spl_not_fatal; });
      const auto collisions = estimate([](const EpisodeRow& r) { return r.collision ? 1.0 : 0.0; });
      const auto timeouts = estimate([](const EpisodeRow& r) { return r.timeout ? 1.0 : 0.0; });
      JsonObject cell;
      cell.add("set", claim_set_name(set))
          .add("episodes_file", "shared/episodes-" + set + ".json")
          .add("final", sealed_set(set))
          .add("name", arm.entry->name)
          .add("rules", arm.rules)
          .add("seeds", arm.seeds)
          .add("episodes", static_cast<int>(seeds * arm.episodes.front().size()))
          .add("success", success.estimate)
          .add("success_ci95", std::vector<double>{success.ci.low, success.ci.high})
          .add("success_collisions_not_fatal", lenient.estimate)
          .add("success_collisions_not_fatal_ci95", std::vector<double>{lenient.ci.low, lenient.ci.high})
          .add("spl", spl.estimate)
          .add("spl_collisions_not_fatal", spl_lenient.estimate)
          .add("collision_rate", collisions.estimate)
          .add("timeout_rate", timeouts.estimate);
      std::string delta = "–";
      if (&arm != &baseline) {
        const std::size_t paired = std::min(seeds, baseline.seeds.size());
        const Measure won = [](const EpisodeRow& r) { return r.success ? 1.0 : 0.0; };
        const auto d = two_level_bootstrap(ClusteredOutcomes::difference(clustered(arm, paired, rooms, won),
                                                                         clustered(baseline, paired, rooms, won)));
        delta = signed_points(d);
        cell.add("difference_to", baseline.entry->name + " (" + baseline.rules + ")")
            .add("success_difference", d.estimate)
            .add("success_difference_ci95", std::vector<double>{d.ci.low, d.ci.high});
      }
      report.cells.add(cell);
      md << "| " << arm.entry->name << " | " << arm.rules << " | " << seeds << " | " << percent_ci(success) << " | "
         << percent_ci(lenient) << " | " << fixed2(spl.estimate) << " | " << fixed2(spl_lenient.estimate) << " | "
         << percent_ci(collisions) << " | " << percent_ci(timeouts) << " | " << delta << " |\n";
    }
    md << "\n";
  }
  report.markdown = md.str();
  return report;
}

}  // namespace hernav::exp
