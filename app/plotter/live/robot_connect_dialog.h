#pragma once

#include <QDialog>
#include <QString>
#include <QStringList>

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QLabel;

namespace apfm::plotter {

/// File → Connect to Robot…: the server's URL (with the recent ones, kept in QSettings, newest
/// first) and the scan and odometry topics (empty: chosen as for bags). OK is refused with a
/// line under the fields while the URL is not one (RobotConnection::parseUrl). Also the span the
/// Series panel shows while following (the last minutes; 0 the whole session), kept too.
class RobotConnectDialog : public QDialog {
  Q_OBJECT

 public:
  explicit RobotConnectDialog(QWidget* parent = nullptr);

  QString url() const;
  QString scanTopic() const;
  QString odomTopic() const;
  /// The Series panel's span while following, in seconds (0: the whole session).
  double seriesSpanS() const;

  /// The span last chosen (QSettings; 120 s, two minutes, at first).
  static double savedSeriesSpanS();
  /// The recent URLs (at most 10), and one more put first.
  static QStringList recentUrls();
  static void addRecentUrl(const QString& url);

  void accept() override;

 private:
  QComboBox* url_;
  QLineEdit* scan_topic_;
  QLineEdit* odom_topic_;
  QDoubleSpinBox* series_minutes_;
  QLabel* error_;
};

}  // namespace apfm::plotter
