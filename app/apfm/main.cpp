#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>

#include "apfm/error.h"
#include "apfm/input_files.h"
#include "command.h"

int main(int argc, char** argv) {
  CLI::App app{"apfm: the Laplace artificial potential field method on LiDAR scans and rooms"};
  app.set_version_flag("--version", std::string("apfm ") + APFM_VERSION);
  app.require_subcommand(1);
  apfm::cli::addFieldsCommand(app);
  apfm::cli::addInspectCommand(app);
  apfm::cli::addScanCommand(app);
  apfm::cli::addImportWorldCommand(app);
  apfm::cli::addSimulateCommand(app);
  apfm::cli::addResolveCommand(app);
  apfm::cli::addGenerateCommand(app);
  apfm::cli::addEvaluateCommand(app);
  apfm::cli::addRecoverCommand(app);
  apfm::cli::addBenchCommand(app);
  // Every command is one shot: none may write over a file it read.
  apfm::InputFiles::guardOutputs();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const apfm::Error& e) {
    std::cerr << "apfm: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "apfm: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
