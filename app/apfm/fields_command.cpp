#include <iostream>
#include <optional>

#include "apfm/angles.h"
#include "apfm/forces_file.h"
#include "apfm/method_registry.h"
#include "apfm/parameters_file.h"
#include "apfm/scan_file.h"
#include "command.h"
#include "method_options.h"

namespace apfm::cli {

void addFieldsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("fields",
                                 "Compute the obstacles, the three fields and the safe "
                                 "direction of one scan file; prints one JSON object");
  struct Options {
    std::string scan;
    bool pretty = false;
    MethodOptions method;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--scan", opt->scan, "Scan file (JSON, formats.md)")->required();
  addMethodOptions(*cmd, opt->method);
  cmd->add_flag("--pretty", opt->pretty, "Indent the JSON output");
  cmd->callback([opt] {
    const Scan scan = readScanFile(opt->scan);
    // The range a scan file gives is the sensor's: it beats a parameters file and the default,
    // and an explicit --range-max beats it.
    const Parameters params = resolveParameters(opt->method, scan.range_max_m);
    // Every method: the fields' methods give their fields, the others their answer.
    const Frame frame = planScanFrame(scan, params);
    // Written straight from the frame: a JSON document of the three fields cost about 1.1 KB
    // per beam (an object of two members per sample), ten million beams 11 GB.
    // --pretty is for reading by eye, on scans of a size one reads.
    if (opt->pretty) {
      std::cout << frameToJson(frame).dump(2) << '\n';
      return;
    }
    std::string out;
    appendFrameJson(out, frame);
    std::cout << out << '\n';
  });
}

}  // namespace apfm::cli
