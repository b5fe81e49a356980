#include <fstream>
#include <iostream>
#include <string>

#include "apfm/bag/recording_file.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/json_file.h"
#include "apfm/json_path.h"
#include "apfm/quoted.h"
#include "apfm/sim/claimed_journal.h"
#include "apfm/sim/journal_file.h"
#include "apfm/sim/journal_reader.h"
#include "apfm/sim/room_file.h"
#include "command.h"

namespace apfm::cli {
namespace {

/// The journal's header as the recording's meta will hold it, checked as strictly as any file
/// this program reads (the journal reader takes what a kill left and is lenient by design):
/// duplicate keys, a version newer than this program's, and a room the simulator rejects are
/// refused rather than carried into the recording.
void checkJournalHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string first;
  std::getline(in, first);
  const std::string where = path + ": line 1";
  const nlohmann::json header = parseJsonText(first, where);
  if (!header.is_object()) return;  // the reader names that itself
  if (const auto v = header.find("version"); v != header.end()) {
    if (!v->is_number_integer() || v->get<long long>() != 1) {
      throw Error(where + ": journal version " + quotedExcerpt(v->dump()) +
                  ", this apfm reads version 1");
    }
  }
  if (const auto room = header.find("room"); room != header.end() && !room->is_null()) {
    (void)sim::roomFromJson(*room, JsonPath(where).key("room"));
  }
}

}  // namespace

void addRecoverCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "recover", "Turn the journal of a killed run (RUN.json.journal) into a recording");
  struct Options {
    std::string journal, out;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("journal", opt->journal, "The journal, RUN.json.journal")->required();
  cmd->add_option("--out", opt->out, "The recording to write (.json or .mcap)")->required();
  cmd->callback([opt] {
    bag::recordingFormatFor(opt->out);
    // A journal being written is not an interrupted run; held while it is read, no other
    // process moves or recovers it meanwhile. It stays: recover only adds the recording.
    using State = sim::JournalFile::State;
    const sim::JournalFile::Probe probe = sim::JournalFile::probe(opt->journal);
    if (probe.state == State::kLive) {
      throw Error(opt->journal + ": a live run" +
                  (probe.owner_pid > 0 ? " (pid " + std::to_string(probe.owner_pid) + ")" : "") +
                  " is still writing this journal: recover it once that run has stopped");
    }
    const auto claim = sim::ClaimedJournal::claim(opt->journal);
    const Run run = sim::readJournal(opt->journal);
    checkJournalHeader(opt->journal);
    for (const auto& w : run.warnings) std::cerr << "apfm: warning: " << w << '\n';
    bag::writeRecording(opt->out, run);
    std::cout << nlohmann::json{{"frames", run.frames.size()},
                                {"status", run.meta->status},
                                {"out", opt->out}}
                     .dump()
              << '\n';
  });
}

}  // namespace apfm::cli
