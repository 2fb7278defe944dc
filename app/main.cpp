// The tandem command line: a thin shell over the library. Every verb lives in app/verbs.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "core/config.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"tandem: coupled quadrupeds carrying a bar through clutter"};
  app.require_subcommand(1);
  std::string config_path = "configs/paper.yaml";
  auto* check = app.add_subcommand("check", "validate a config file");
  check->add_option("--config", config_path, "config file")->check(CLI::ExistingFile);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*check) {
      tandem::load_config(config_path);
      std::printf("%s: ok\n", config_path.c_str());
    }
  } catch (const tandem::UserError& e) {
    std::fprintf(stderr, "tandem: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
