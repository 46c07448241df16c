// The pipeline's four stages, collect -> train_ae -> train -> eval, as functions of the run's whole
// config. The CLI's commands and the experiments call these and nothing below them, so a stage
// runs the same way from either. Each stage sets the thread count the config asks for; the
// writing stages also create the run folder, lock it while they run (pipeline/run_dir.hpp) and
// write config.resolved.yaml into it.
#pragma once
#include "hernav/ae/collect.hpp"
#include "hernav/ae/trainer.hpp"
#include "hernav/pipeline/config.hpp"
#include "hernav/rl/evaluate_run.hpp"
#include "hernav/rl/trainer.hpp"

namespace hernav::pipeline {

// Frames for the autoencoder from the config's scenes (and generated rooms), into the run's dataset.
ae::CollectSummary collect(Config config);

// The autoencoder on the run's dataset (resumes from ae_latest.ckpt unless ae.train.resume is off).
ae::TrainSummary train_ae(Config config);

// The agent on the frozen encoder (resumes from agent_latest.ckpt unless rl.train.resume is off).
// Stops after `stop_after` episodes of this call when > 0 (benchmarks, tests of resuming).
rl::AgentTrainSummary train(Config config, int stop_after = 0);

// Greedy episodes of the run's agent (or request.checkpoint), metrics and figures in request.output,
// in the config's precision.
rl::EvalResult eval(const Config& config, rl::EvalRequest request);

}  // namespace hernav::pipeline
