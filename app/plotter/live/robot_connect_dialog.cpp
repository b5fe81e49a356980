#include "live/robot_connect_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include "apfm/error.h"
#include "error_line.h"
#include "live/robot_connection.h"

namespace apfm::plotter {
namespace {

const QString kRecentKey = QStringLiteral("robot/recentUrls");
const QString kSpanKey = QStringLiteral("robot/seriesSpanS");
constexpr int kMaxRecent = 10;

}  // namespace

RobotConnectDialog::RobotConnectDialog(QWidget* parent)
    : QDialog(parent),
      url_(new QComboBox(this)),
      scan_topic_(new QLineEdit(this)),
      odom_topic_(new QLineEdit(this)),
      series_minutes_(new QDoubleSpinBox(this)),
      error_(new QLabel(this)) {
  setWindowTitle(tr("Connect to Robot"));
  url_->setEditable(true);
  url_->addItems(recentUrls());
  if (url_->count() == 0) url_->setEditText(QStringLiteral("ws://localhost:8765"));
  url_->setMinimumContentsLength(28);
  url_->setToolTip(
      tr("The robot's Foxglove WebSocket server: on the robot, "
         "ros2 launch foxglove_bridge foxglove_bridge_launch.xml (port 8765)"));
  scan_topic_->setPlaceholderText(tr("the only LaserScan, else /scan"));
  odom_topic_->setPlaceholderText(tr("the only Odometry, else /odom"));
  series_minutes_->setRange(0.0, 24 * 60.0);
  series_minutes_->setDecimals(1);
  series_minutes_->setSuffix(tr(" min"));
  series_minutes_->setSpecialValueText(tr("the whole session"));
  series_minutes_->setValue(savedSeriesSpanS() / 60.0);
  series_minutes_->setToolTip(
      tr("While following the robot, the Series panel shows its last minutes; scrubbed back or "
         "disconnected, the whole session"));
  error_->setWordWrap(true);
  error_->hide();
  auto* form = new QFormLayout;
  form->addRow(tr("Server &URL:"), url_);
  form->addRow(tr("&Scan topic:"), scan_topic_);
  form->addRow(tr("&Odometry topic:"), odom_topic_);
  form->addRow(tr("Series over the &last:"), series_minutes_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("&Connect"));
  connect(buttons, &QDialogButtonBox::accepted, this, &RobotConnectDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(error_);
  layout->addWidget(buttons);
}

QString RobotConnectDialog::url() const { return url_->currentText().trimmed(); }
QString RobotConnectDialog::scanTopic() const { return scan_topic_->text().trimmed(); }
QString RobotConnectDialog::odomTopic() const { return odom_topic_->text().trimmed(); }
double RobotConnectDialog::seriesSpanS() const { return series_minutes_->value() * 60.0; }

double RobotConnectDialog::savedSeriesSpanS() {
  bool ok = false;
  const double seconds = QSettings().value(kSpanKey, 120.0).toDouble(&ok);
  return ok && seconds >= 0.0 ? seconds : 120.0;
}

void RobotConnectDialog::accept() {
  try {
    RobotConnection::parseUrl(url());
  } catch (const apfm::Error& e) {
    error_->setText(errorLine(QString::fromUtf8(e.what())));
    error_->show();
    return;
  }
  QSettings().setValue(kSpanKey, seriesSpanS());
  QDialog::accept();
}

QStringList RobotConnectDialog::recentUrls() {
  return QSettings().value(kRecentKey).toStringList();
}

void RobotConnectDialog::addRecentUrl(const QString& url) {
  QStringList urls = recentUrls();
  urls.removeAll(url);
  urls.prepend(url);
  while (urls.size() > kMaxRecent) urls.removeLast();
  QSettings().setValue(kRecentKey, urls);
}

}  // namespace apfm::plotter
