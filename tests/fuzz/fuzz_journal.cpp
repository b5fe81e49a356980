#include "apfm/sim/journal_reader.h"
#include "fuzz_input_file.h"

APFM_FUZZ_READER(apfm::sim::readJournal)
