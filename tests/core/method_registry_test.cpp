#include "apfm/method_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "apfm/error.h"
#include "apfm/json_path.h"
#include "apfm/kernel.h"
#include "apfm/parameters_file.h"
#include "test_scans.h"

namespace apfm {
namespace {

using testing::HasSubstr;

TEST(MethodRegistryTest, TheWordsOfTheIssueInOrder) {
  std::vector<std::string> names;
  for (const Method& m : methods()) names.emplace_back(m.name);
  EXPECT_EQ(names, (std::vector<std::string>{"laplace", "gaussian", "sech", "logistic", "apf",
                                             "dwa", "vfh", "ftg", "exec"}));
  EXPECT_EQ(methodWordsText(),
            "laplace, gaussian, sech, logistic, apf, dwa, vfh, ftg, exec:COMMAND");
  // Every kernel is a method word.
  for (const std::string& k : kernelNames()) EXPECT_EQ(methodByName(k).stored_kernel, k);
}

TEST(MethodRegistryTest, WordsRoundTripThroughTheStoredMethod) {
  for (const std::string word :
       {"laplace", "sech", "apf", "dwa", "vfh", "ftg", "exec:python3 x.py"}) {
    Parameters p;
    applyMethodWord(word, p);
    EXPECT_EQ(methodWord(p), word);
    p.validate();
  }
  Parameters p;
  applyMethodWord("gaussian", p);
  EXPECT_EQ(p.method, "apfm");
  EXPECT_EQ(p.kernel, "gaussian");
  applyMethodWord("exec:./my planner", p);
  EXPECT_EQ(p.method, "exec");
  EXPECT_EQ(p.exec_command, "./my planner");
}

TEST(MethodRegistryTest, UnknownWordsSayWhatIsKnown) {
  try {
    methodByName("dwaa");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown method 'dwaa'; did you mean 'dwa'?"));
    EXPECT_THAT(e.what(), HasSubstr("exec:COMMAND"));
  }
  EXPECT_THROW(methodByName("exec:"), Error);
  Parameters p;
  p.method = "rrt";
  EXPECT_THROW(p.validate(), Error);
}

TEST(MethodRegistryTest, EveryParameterHasAUnitBoundsAndItsDefaultWithin) {
  for (const Method& m : methods()) {
    EXPECT_NE(std::string(m.description), "") << m.name;
    for (const MethodParameter& p : m.parameters) {
      EXPECT_LE(p.min, p.default_value) << p.name;
      EXPECT_LE(p.default_value, p.max) << p.name;
      EXPECT_EQ(methodParameterByName(p.name)->default_value, p.default_value) << p.name;
      const Parameters defaults;
      EXPECT_EQ(methodParameterValue(defaults, p), p.default_value) << p.name;
    }
  }
}

TEST(MethodRegistryTest, BaselineParametersReadWriteAndAreBounded) {
  const nlohmann::json file = {{"method", "dwa"}, {"dwa_max_accel", 2.5}, {"vfh_sector_deg", 10}};
  const Parameters p = parametersFromJson(file, JsonPath("p.json"));
  EXPECT_EQ(p.method_values.at("dwa_max_accel"), 2.5);
  EXPECT_EQ(parametersFromJson(parametersToJson(p), JsonPath("again")), p);
  try {
    parametersFromJson({{"dwa_max_accel", -1.0}}, JsonPath("p.json"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("dwa_max_accel"));
  }
  EXPECT_THROW(parametersFromJson({{"dwa_bogus", 1.0}}, JsonPath("p.json")), Error);
}

TEST(MethodRegistryTest, EveryMethodButExecAnswersOneScan) {
  const Scan scan = test::makeScan(360, -179.0, 1.0, 3.0);
  for (const Method& m : methods()) {
    if (std::string_view(m.name) == "exec") continue;
    Parameters p;
    applyMethodWord(m.name, p);
    const Frame f = planScanFrame(scan, p);
    EXPECT_TRUE(f.scan) << m.name;
    EXPECT_TRUE(f.safe_angle_deg || f.command_v_mps) << m.name;
    EXPECT_EQ(f.total.empty(), m.fields == nullptr) << m.name;
  }
}

}  // namespace
}  // namespace apfm
