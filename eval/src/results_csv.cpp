#include "apfm/eval/results_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/quoted.h"

namespace apfm::eval {
namespace {

const std::vector<std::string> kColumns = {"room",
                                           "difficulty",
                                           "method",
                                           "status",
                                           "steps",
                                           "path_length_m",
                                           "path_efficiency",
                                           "min_clearance_m",
                                           "mean_clearance_m",
                                           "heading_oscillation_deg",
                                           "mean_compute_us",
                                           "max_compute_us",
                                           "time_s",
                                           "score"};
// Files written before time_s and score existed still read (their runs have no score).
const std::size_t kOldColumns = 12;

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> splitRow(const std::string& line, const std::string& where) {
  std::vector<std::string> cells(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else if (c != '\r') {
      cells.back() += c;
    }
  }
  if (in_quotes) throw Error(where + ": unterminated quote");
  return cells;
}

/// A cell of a number column. The writer writes "inf" for a clearance in a room with nothing to
/// meet, and no other non-finite value: any other nan or inf (spelled however strtod reads it)
/// is no result of `apfm evaluate` and would poison the summary's means.
double parseNumber(const std::string& cell, const std::string& where, const std::string& column,
                   bool may_be_infinite = false) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size()) {
    throw Error(where + ": column " + column + ": " + quotedExcerpt(cell) + " is not a number");
  }
  if (std::isnan(v) || (std::isinf(v) && !(may_be_infinite && v > 0))) {
    throw Error(where + ": column " + column + ": " + quotedExcerpt(cell) +
                (may_be_infinite ? " is not a number >= 0 or inf" : " is not a finite number"));
  }
  return v;
}

}  // namespace

std::string resultsToCsv(const std::vector<RunMetrics>& rows) {
  std::string out;
  for (std::size_t i = 0; i < kColumns.size(); ++i) out += (i ? "," : "") + kColumns[i];
  out += '\n';
  for (const RunMetrics& r : rows) {
    out += quoted(r.room) + ',' + quoted(r.difficulty) + ',' + quoted(r.method) + ',' +
           quoted(r.status) + ',' + std::to_string(r.steps) + ',' + number(r.path_length_m) + ',' +
           number(r.path_efficiency) + ',' + number(r.min_clearance_m) + ',' +
           number(r.mean_clearance_m) + ',' + number(r.heading_oscillation_deg) + ',' +
           number(r.mean_compute_us) + ',' + number(r.max_compute_us) + ',' + number(r.time_s) +
           ',' + (r.score ? number(*r.score) : std::string()) + '\n';
  }
  return out;
}

void writeResultsCsv(const std::string& path, const std::vector<RunMetrics>& rows) {
  writeFileAtomic(path, resultsToCsv(rows));
}

std::vector<RunMetrics> parseResultsCsv(const std::string& text, const std::string& source) {
  // A NUL would end a cell's text early wherever it is read as a C string: refused, with its line.
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    const auto line =
        std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
    throw Error(source + ": line " + std::to_string(line + 1) + ": a NUL byte, not CSV text");
  }
  std::istringstream in(text);
  std::string line;
  std::size_t line_no = 0;
  std::vector<RunMetrics> rows;
  bool header = false;
  std::size_t columns = kColumns.size();
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = source + ": line " + std::to_string(line_no);
    const auto cells = splitRow(line, where);
    if (!header) {
      const std::vector<std::string> old(kColumns.begin(), kColumns.begin() + kOldColumns);
      if (cells == old) columns = kOldColumns;
      if (cells != kColumns && cells != old) {
        throw Error(where + ": not a results file of `apfm evaluate` (the header differs)");
      }
      header = true;
      continue;
    }
    if (cells.size() != columns) {
      throw Error(where + ": " + std::to_string(cells.size()) + " cells, expected " +
                  std::to_string(columns));
    }
    RunMetrics r;
    r.room = cells[0];
    r.difficulty = cells[1];
    r.method = cells[2];
    r.status = cells[3];
    const double steps = parseNumber(cells[4], where, kColumns[4]);
    if (steps < 0 || steps != std::floor(steps) || steps > 1e9) {
      throw Error(where + ": column steps: " + quotedExcerpt(cells[4]) + " is not a step count");
    }
    r.steps = static_cast<int>(steps);
    double* fields[] = {&r.path_length_m,    &r.path_efficiency,         &r.min_clearance_m,
                        &r.mean_clearance_m, &r.heading_oscillation_deg, &r.mean_compute_us,
                        &r.max_compute_us};
    for (std::size_t i = 0; i < 7; ++i) {
      const bool clearance = fields[i] == &r.min_clearance_m || fields[i] == &r.mean_clearance_m;
      *fields[i] = parseNumber(cells[5 + i], where, kColumns[5 + i], clearance);
    }
    if (columns == kColumns.size()) {
      r.time_s = parseNumber(cells[12], where, kColumns[12]);
      if (!cells[13].empty()) r.score = parseNumber(cells[13], where, kColumns[13]);
    }
    rows.push_back(std::move(r));
  }
  if (!header) throw Error(source + ": the file is empty");
  return rows;
}

std::vector<RunMetrics> readResultsCsv(const std::string& path) {
  return parseResultsCsv(readTextFile(path), path);
}

}  // namespace apfm::eval
