#include "maybe_double.h"

#include <QTest>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "apfm/run.h"
#include "run_facts.h"

namespace apfm::plotter {

class MaybeDoubleTest : public QObject {
  Q_OBJECT

 private slots:
  void readsAsAnOptionalDouble();
  void nanIsNone();
  void convertsBothWaysWithStdOptional();
  void factsKeepTheirValuesAndTheirNones();
};

void MaybeDoubleTest::readsAsAnOptionalDouble() {
  QCOMPARE(sizeof(MaybeDouble), sizeof(double));
  MaybeDouble none;
  QVERIFY(!none);
  QVERIFY(!none.has_value());
  QCOMPARE(none.value_or(4.5), 4.5);
  QVERIFY_THROWS_EXCEPTION(std::bad_optional_access, none.value());

  MaybeDouble zero = 0.0;  // a value that is false as a double is still a value
  QVERIFY(zero);
  QCOMPARE(*zero, 0.0);
  QCOMPARE(zero.value(), 0.0);
  MaybeDouble negative = -2.25;
  QCOMPARE(negative.value_or(1.0), -2.25);
  negative.reset();
  QVERIFY(!negative);
  negative = std::nullopt;
  QVERIFY(!negative);
  negative = std::numeric_limits<double>::infinity();
  QVERIFY(negative);
  QVERIFY(std::isinf(*negative));

  QVERIFY(MaybeDouble() == MaybeDouble(std::nullopt));
  QVERIFY(MaybeDouble(1.0) == MaybeDouble(1.0));
  QVERIFY(!(MaybeDouble(1.0) == MaybeDouble(2.0)));
  QVERIFY(!(MaybeDouble(1.0) == MaybeDouble()));
}

void MaybeDoubleTest::nanIsNone() {
  const MaybeDouble nan = std::numeric_limits<double>::quiet_NaN();
  QVERIFY(!nan);
  QCOMPARE(nan.value_or(7.0), 7.0);
  QVERIFY(nan == MaybeDouble());
  const MaybeDouble from_optional = std::optional<double>(std::nan(""));
  QVERIFY(!from_optional);
}

void MaybeDoubleTest::convertsBothWaysWithStdOptional() {
  const std::optional<double> some = 3.5;
  const MaybeDouble held = some;
  QVERIFY(held);
  QCOMPARE(*held, 3.5);
  const std::optional<double> back = held;
  QVERIFY(back.has_value());
  QCOMPARE(*back, 3.5);
  const std::optional<double> none_back = MaybeDouble();
  QVERIFY(!none_back.has_value());
  const MaybeDouble from_none = std::optional<double>();
  QVERIFY(!from_none);
}

void MaybeDoubleTest::factsKeepTheirValuesAndTheirNones() {
  // A frame with a time, a pose and a scan, and one with none of them: the facts say so.
  apfm::Run run;
  apfm::Frame timed;
  timed.time_s = 0.0;
  timed.pose_world = apfm::Pose2D{1.0, 2.0, 0.0};
  apfm::Scan scan;
  scan.angle_min_rad = 0.0;
  scan.increment_rad = 2.0 * M_PI / 4.0;
  scan.ranges_m = {1.5, std::nan(""), 0.75, 2.0};
  scan.range_max_m = 3.5;
  timed.scan = scan;
  timed.safe_angle_deg = 10.0;
  run.frames.push_back(timed);
  run.frames.push_back(apfm::Frame{});
  const RunFacts facts = runFacts(run, apfm::Parameters{}, false);
  QCOMPARE(facts.frames.size(), std::size_t{2});
  const FrameFacts& a = facts.frames[0];
  QVERIFY(a.time_s);
  QCOMPARE(*a.time_s, 0.0);
  QVERIFY(a.has_pose);
  QVERIFY(a.min_range_m);
  QCOMPARE(*a.min_range_m, 0.75);
  QVERIFY(a.far_range_m);
  QCOMPARE(*a.far_range_m, 2.0);
  QVERIFY(!a.safe_rate);
  const FrameFacts& b = facts.frames[1];
  QVERIFY(!b.time_s);
  QVERIFY(!b.has_pose);
  QVERIFY(!b.min_range_m);
  QVERIFY(!b.far_range_m);
  QVERIFY(!b.clearance_m);
  QVERIFY(!b.safe_angle_deg);
}

}  // namespace apfm::plotter

QTEST_GUILESS_MAIN(apfm::plotter::MaybeDoubleTest)
#include "maybe_double_test.moc"
