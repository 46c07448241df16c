// The files of a run folder, named once. A run folder holds one pipeline's stages (collect,
// train-ae, train, eval; docs/reliability.md): every stage, the trainers, experiments and the
// Python package find a run's files here, so a name is never spelled twice.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace hernav {

class RunFiles {
 public:
  explicit RunFiles(std::filesystem::path dir) : dir_(std::move(dir)) {}
  const std::filesystem::path& dir() const { return dir_; }

  // Every key of the run's config, defaults filled in (written by every stage).
  std::filesystem::path config() const { return dir_ / "config.resolved.yaml"; }
  // collect: the frames (dataset.path may name another folder).
  std::filesystem::path dataset() const { return dir_ / "dataset"; }

  // train-ae: the checkpoint it resumes from, the one agents use, and its report.
  std::filesystem::path ae_latest() const { return dir_ / "ae_latest.ckpt"; }
  std::filesystem::path ae_best() const { return dir_ / kAeBest; }
  std::filesystem::path ae_summary() const { return dir_ / "ae_summary.json"; }
  std::filesystem::path ae_loss_csv() const { return dir_ / "ae_loss.csv"; }
  std::filesystem::path ae_loss_png() const { return dir_ / "ae_loss.png"; }
  // Originals beside reconstructions of one kind of frame: recon_train.png, recon_validation.png, ...
  std::filesystem::path reconstructions(std::string_view split) const {
    return dir_ / ("recon_" + std::string(split) + ".png");
  }

  // train: the checkpoint it resumes from (rank 0's; MPI rank r > 0 keeps its own replay and RNG
  // in agent_latest.rank<r>.ckpt), one row per episode and one per evaluation.
  std::filesystem::path agent_latest() const { return agent_rank(0); }
  std::filesystem::path agent_rank(int rank) const {
    return dir_ / (rank == 0 ? std::string("agent_latest.ckpt") : "agent_latest.rank" + std::to_string(rank) + ".ckpt");
  }
  std::filesystem::path train_log() const { return dir_ / "train.csv"; }
  std::filesystem::path eval_log() const { return dir_ / "eval.csv"; }

  // A shipped agent's folder (models/general/) says so here, with where it came from; eval then
  // writes its report elsewhere, so that the shipped files stay as committed.
  std::filesystem::path shipped() const { return dir_ / "shipped.json"; }

  // eval: its folder (metrics and figures; `hernav eval --output` may name another).
  std::filesystem::path eval_dir() const { return dir_ / "eval"; }
  // The metrics file of an evaluation folder.
  static std::filesystem::path metrics(const std::filesystem::path& eval_dir) { return eval_dir / "eval.json"; }
  // Its table of episodes, a row each.
  static std::filesystem::path episode_table(const std::filesystem::path& eval_dir) { return eval_dir / "episodes.csv"; }

  // The name the autoencoder's best checkpoint has in every run folder (ae_summary.json names it).
  static constexpr const char* kAeBest = "ae_best.ckpt";

  // Whether an entry of a run folder (a file or folder name) was written by train-ae, or by
  // train and eval (its checkpoints and logs, eval's folder, an experiment's evaluations and
  // result): a stage starting from scratch sets these aside (pipeline/set_aside.hpp).
  static bool autoencoder_output(std::string_view name) {
    return name.starts_with("ae_") || name.starts_with("recon_");
  }
  static bool agent_output(std::string_view name) {
    return name.starts_with("agent_") || name.starts_with("train.csv") || name.starts_with("eval.csv") ||
           name == "eval" || name.starts_with("eval-") || name.starts_with("result.json");
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace hernav
