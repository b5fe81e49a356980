#pragma once

#include <QTextStream>

#include "export/export_options.h"

class QCommandLineParser;

namespace apfm::plotter {

/// The headless side of apfm-plotter: `--export DIR` and `--report FILE` with their options.

/// Adds --export, --report, --frames, --format, --size and --panels to `parser`.
void addExportOptions(QCommandLineParser& parser);
/// True when the parsed command line asked for an export or a report.
bool exportRequested(const QCommandLineParser& parser);
/// Runs the export and the report the parsed command line asks for (for a results table, the
/// export of its charts). Lists each file written on
/// `out`, progress and errors on `err`; returns 0, 2 for bad input (options, file), 1 when
/// writing fails.
int runExportCommand(const QCommandLineParser& parser, QTextStream& out, QTextStream& err);
/// True for a results table of `apfm evaluate` (a .csv): --export writes its charts instead of
/// frame plots.
bool isResultsTable(const QString& path);
/// The same from options already gathered.
int runExport(const ExportOptions& options, QTextStream& out, QTextStream& err);

}  // namespace apfm::plotter
