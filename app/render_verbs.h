#pragma once
// The command line's video verb: `tandem render`, a rollout (run now, or a recorded one) rendered by MuJoCo's
// renderer offscreen and encoded by ffmpeg (src/render).
#include <CLI/CLI.hpp>

#include "cli_util.h"

namespace tandem::cli {

/// Registers `tandem render`: --scenario runs a rollout and renders it, --replay DIR renders what `tandem rollout`
/// recorded in DIR; writes the video --out and reports the frame time.
void add_render_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);

}  // namespace tandem::cli
