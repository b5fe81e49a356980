#pragma once

#include <CLI/CLI.hpp>

namespace apfm::cli {

// Each subcommand lives in its own file and adds itself to the parser. Its callback throws
// apfm::Error on bad input; main() turns that into one line on stderr and exit code 2.
void addFieldsCommand(CLI::App& app);
void addInspectCommand(CLI::App& app);
void addScanCommand(CLI::App& app);
void addImportWorldCommand(CLI::App& app);
void addSimulateCommand(CLI::App& app);
void addResolveCommand(CLI::App& app);
void addGenerateCommand(CLI::App& app);
void addEvaluateCommand(CLI::App& app);
void addRecoverCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
// The `apfm bench` subcommands, each in its own file, added by addBenchCommand.
void addBenchFieldsCommand(CLI::App& bench);
void addBenchLoadCommand(CLI::App& bench);
void addBenchMakeBarnCommand(CLI::App& bench);
void addBenchMakeFileCommand(CLI::App& bench);
void addBenchMakeScansCommand(CLI::App& bench);
void addBenchRaycastCommand(CLI::App& bench);
/// `apfm bench make-bag` and `apfm bench bag` (bench_bag_command.cpp).
void addBenchBagCommands(CLI::App& bench);

}  // namespace apfm::cli
