#include "apfm/parameters_file.h"
#include "fuzz_input_file.h"

APFM_FUZZ_READER(apfm::readParametersFile)
