#pragma once
// The command line's export verb: `tandem export --policy FILE --format mlp|onnx --out FILE`, a trained policy as
// a core/MlpPolicy .mlp (tandem's own deployment, the ROS node) or as an ONNX graph for ONNX Runtime
// (export/onnx_export.h, docs/onnx.md).
#include <CLI/CLI.hpp>

#include "cli_util.h"

namespace tandem::cli {

/// Registers `tandem export`.
void add_export_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);

}  // namespace tandem::cli
