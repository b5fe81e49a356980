#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "apfm/error.h"
#include "apfm/fifo_notice.h"
#include "apfm/input_files.h"
#include "apfm/quoted.h"
#include "command.h"
#include "usage_error.h"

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
  apfm::FifoNotice::enable("apfm");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --help-all, --version: printed on stdout, exit 0
  } catch (const CLI::ParseError& e) {
    // Every usage error of every subcommand, whoever added its options: one line, exit 2.
    std::cerr << apfm::cli::usageErrorLine(app, std::vector<std::string>(argv + 1, argv + argc), e)
              << '\n';
    return apfm::cli::kUsageExitCode;
  } catch (const apfm::Error& e) {
    std::cerr << "apfm: " << apfm::cutLine(e.what()) << '\n';
    return apfm::cli::kUsageExitCode;
  } catch (const std::bad_alloc&) {
    // Out of memory names no file by itself: the command line does.
    std::string command;
    for (int i = 1; i < argc; ++i) command += std::string(i > 1 ? " " : "") + argv[i];
    std::cerr << "apfm: "
              << apfm::cutLine("out of memory (an input larger than this machine can hold?): " +
                               command)
              << '\n';
    return apfm::cli::kUsageExitCode;
  } catch (const std::exception& e) {
    std::cerr << "apfm: " << apfm::cutLine(e.what()) << '\n';
    return apfm::cli::kUsageExitCode;
  }
  return 0;
}
