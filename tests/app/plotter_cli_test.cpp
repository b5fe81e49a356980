// Every usage error of `apfm-plotter` as a row: its arguments, whether a display is there, the
// exit code and the words its one stderr line must hold. The program itself runs (QProcess), as
// a user or a CI script would start it.
#include <QDir>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "test_support.h"

namespace apfm::plotter {

namespace {

const QString kNode = QStringLiteral(APFM_SAMPLES_DIR "/paper_node/paper_node_small.json");

}  // namespace

class PlotterCliTest : public QObject {
  Q_OBJECT

 private slots:
  void usageErrors_data();
  void usageErrors();
  void hugeFileNameMakesAShortLine();
};

void PlotterCliTest::usageErrors_data() {
  QTest::addColumn<QStringList>("arguments");
  QTest::addColumn<bool>("display");  // false: DISPLAY, WAYLAND_DISPLAY, QT_QPA_PLATFORM unset
  QTest::addColumn<int>("exit_code");
  QTest::addColumn<QStringList>("words");
  const QString node = kNode;
  QTest::newRow("unknown option") << QStringList{"--bogus"} << true << 2
                                  << QStringList{"apfm-plotter: unknown option --bogus"};
  QTest::newRow("unknown option, no display")
      << QStringList{"--bogus"} << false << 2 << QStringList{"unknown option --bogus"};
  QTest::newRow("typo of --export, no display")
      << QStringList{"--exprot", "out", node} << false << 2
      << QStringList{"unknown option --exprot", "did you mean --export?"};
  QTest::newRow("typo of --theme")
      << QStringList{"--them", "dark"} << true << 2 << QStringList{"did you mean --theme?"};
  QTest::newRow("no display, no export")
      << QStringList{node} << false << 2
      << QStringList{"no display", "DISPLAY", "--export DIR", "--report"};
  QTest::newRow("no display, nothing at all")
      << QStringList{} << false << 2 << QStringList{"no display"};
  QTest::newRow("theme purple") << QStringList{"--theme", "purple", node} << false << 2
                                << QStringList{"--theme", "light or dark", "purple"};
  QTest::newRow("theme purple with an export")
      << QStringList{"--theme", "purple", "--export", "out", node} << false << 2
      << QStringList{"--theme", "purple"};
  QTest::newRow("frames without an export")
      << QStringList{"--frames", "0", node} << false << 2
      << QStringList{"--frames", "--export DIR or --report FILE"};
  QTest::newRow("format without an export")
      << QStringList{"--format", "svg", node} << true << 2 << QStringList{"--format"};
  QTest::newRow("size without an export")
      << QStringList{"--size", "10x10", node} << true << 2 << QStringList{"--size"};
  QTest::newRow("report .docx") << QStringList{"--report", "x.docx", node} << false << 2
                                << QStringList{"--report x.docx", ".pdf or .html", "not .docx"};
  QTest::newRow("report without extension")
      << QStringList{"--report", "x", node} << false << 2 << QStringList{"--report x", ".pdf"};
  QTest::newRow("frame -1") << QStringList{"--frame", "-1", node} << true << 2
                            << QStringList{"--frame", "'-1'", "not a frame number"};
  QTest::newRow("frame missing value")
      << QStringList{"--frame"} << true << 2 << QStringList{"--frame needs a value"};
  QTest::newRow("export of no file")
      << QStringList{"--export", "out"} << false << 2 << QStringList{"give the FILE"};
  QTest::newRow("unknown format") << QStringList{"--export", "out", "--format", "gif", node}
                                  << false << 2 << QStringList{"--format", "gif"};
  QTest::newRow("bad size") << QStringList{"--export", "out", "--size", "0x0", node} << false << 2
                            << QStringList{"--size"};
  QTest::newRow("unknown panel") << QStringList{"--export", "out", "--panels", "map", node} << false
                                 << 2 << QStringList{"map"};
  QTest::newRow("layout with an export")
      << QStringList{"--layout", "l.json", "--export", "out", node} << false << 2
      << QStringList{"--layout", "not with --export"};
  QTest::newRow("layout missing value")
      << QStringList{"--layout"} << true << 2 << QStringList{"--layout needs a value"};
  // Issue 29: a hostile word of 10 kB makes a line of at most 300 characters.
  QTest::newRow("10 kB option") << QStringList{"--" + QString(10000, QLatin1Char('x'))} << false
                                << 2 << QStringList{"unknown option", "more characters"};
  QTest::newRow("help") << QStringList{"--help"} << false << 0 << QStringList{};
  QTest::newRow("version") << QStringList{"--version"} << false << 0 << QStringList{};
}

void PlotterCliTest::usageErrors() {
  QFETCH(QStringList, arguments);
  QFETCH(bool, display);
  QFETCH(int, exit_code);
  QFETCH(QStringList, words);
  QTemporaryDir dir;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  if (!display) {
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) {
      env.remove(QString::fromLatin1(name));
    }
  }
  QProcess plotter;
  plotter.setProcessEnvironment(env);
  plotter.setWorkingDirectory(dir.path());
  plotter.start(QStringLiteral(APFM_PLOTTER_EXE), arguments);
  QVERIFY(plotter.waitForFinished(60000));
  QCOMPARE(plotter.exitStatus(), QProcess::NormalExit);
  const QString err = QString::fromUtf8(plotter.readAllStandardError());
  QVERIFY2(plotter.exitCode() == exit_code, qPrintable(err));
  if (exit_code == 0) {
    QVERIFY(!plotter.readAllStandardOutput().isEmpty());
    return;
  }
  // A usage error is decided before Qt starts: the one line is all there is on stderr.
  const QStringList lines = err.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  QVERIFY2(lines.size() == 1, qPrintable(err));
  QVERIFY2(lines.front().startsWith(QLatin1String("apfm-plotter: ")), qPrintable(err));
  for (const QString& word : words) QVERIFY2(lines.front().contains(word), qPrintable(err));
  QVERIFY2(lines.front().size() <= 300, qPrintable(QString::number(lines.front().size())));
  QVERIFY(plotter.readAllStandardOutput().isEmpty());
  QVERIFY2(QDir(dir.path()).isEmpty(), "nothing written");
}

// Issue 29: the error of a file whose name is 10 kB long is one line of at most 300 characters
// (read after Qt started, so Qt's own lines may come before it).
void PlotterCliTest::hugeFileNameMakesAShortLine() {
  QString hostile = QStringLiteral("/nonexistent");
  while (hostile.size() < 10000) hostile += QStringLiteral("/a_folder_of_a_hostile_name");
  QTemporaryDir dir;
  QProcess plotter;
  plotter.setWorkingDirectory(dir.path());
  plotter.start(QStringLiteral(APFM_PLOTTER_EXE),
                {QStringLiteral("--export"), QStringLiteral("out"), hostile + "/run.json"});
  QVERIFY(plotter.waitForFinished(60000));
  QCOMPARE(plotter.exitCode(), 2);
  const QString err = QString::fromUtf8(plotter.readAllStandardError());
  QStringList ours;
  for (const QString& line : err.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
    if (line.startsWith(QLatin1String("apfm-plotter: "))) ours.append(line);
  }
  QVERIFY2(ours.size() == 1, qPrintable(err));
  QVERIFY2(ours.front().size() <= 300, qPrintable(QString::number(ours.front().size())));
  QVERIFY2(ours.front().contains(QLatin1String("more characters")), qPrintable(err));
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::PlotterCliTest)
#include "plotter_cli_test.moc"
