#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace apfm::cli {

/// The one line of a usage error: "apfm: <what>" naming the command, option or word at fault
/// and what was expected, with "did you mean ...?" for a mistyped command or option. `args` are
/// argv without the program name; `error` is what CLI11 threw while parsing them (never a
/// CLI::Success). The line has no newline.
///
/// Every CLI11 parse error is covered, so that options any subcommand adds get the same form:
/// an unknown command or option found in `args` is named first (it is usually why the rest
/// failed); otherwise RequiredError, ArgumentMismatch, ConversionError, ValidationError,
/// ExcludesError, RequiresError and ExtrasError each get their own sentence, and any other
/// ParseError its CLI11 text after the command's name.
std::string usageErrorLine(const CLI::App& root, const std::vector<std::string>& args,
                           const CLI::ParseError& error);

/// The process exit code of every usage error.
inline constexpr int kUsageExitCode = 2;

}  // namespace apfm::cli
