#include "parameters_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>
#include <algorithm>
#include <cmath>
#include <string>

#include "apfm/kernel.h"

namespace apfm::plotter {

namespace {
// Slider positions per parameter; fine enough to drag smoothly, coarse enough to stay cheap.
constexpr int kSliderSteps = 1000;
// The method box holds "apfm:<kernel>" for the APFM with a kernel, "apf" for the classic one.
const QString kApfItem = QStringLiteral("apf");
}  // namespace

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent), method_(new QComboBox(this)) {
  auto* form = new QFormLayout(this);
  for (const std::string& kernel : apfm::kernelNames()) {
    const QString name = QString::fromStdString(kernel);
    method_->addItem(tr("APFM, %1 kernel").arg(name), QStringLiteral("apfm:") + name);
  }
  method_->addItem(tr("Classic APF"), kApfItem);
  method_->setToolTip(tr("The method: the APFM with a kernel, or the classic APF (eq. 1-3)"));
  form->addRow(tr("Method"), method_);
  connect(method_, &QComboBox::currentIndexChanged, this, &ParametersPanel::applyMethod);

  // The slider spans the usual values; the box takes every value the parameters allow
  // (Parameters::validate), so a run made with a 30 m range shows 30 m, not the slider's end.
  addRow(QStringLiteral("threshold"), tr("Threshold"), &apfm::Parameters::threshold, 0.05, 6.0,
         0.05, tr(" m"), {0.01, apfm::kMaxParameterLengthM});
  addRow(QStringLiteral("robot_width"), tr("Robot width"), &apfm::Parameters::robot_width, 0.0, 1.0,
         0.01, tr(" m"), {0.0, apfm::kMaxParameterLengthM});
  addRow(QStringLiteral("range_max"), tr("Range"), &apfm::Parameters::range_max, 0.5, 12.0, 0.1,
         tr(" m"), {0.01, apfm::kMaxParameterLengthM});
  addRow(QStringLiteral("gamma"), tr("Gamma"), &apfm::Parameters::gamma, 0.0, 30.0, 0.01, QString(),
         {0.0, apfm::kMaxParameterGain});
  addRow(QStringLiteral("goal_deg"), tr("Goal direction"), &apfm::Parameters::goal_deg, -180.0,
         180.0, 1.0, tr("°"), {-apfm::kMaxParameterAngleDeg, apfm::kMaxParameterAngleDeg});
  addRow(QStringLiteral("speed"), tr("Speed"), &apfm::Parameters::speed, 0.01, 1.0, 0.01,
         tr(" m/s"), {0.0, apfm::kMaxParameterSpeedMps});
  addRow(QStringLiteral("step_time"), tr("Step time"), &apfm::Parameters::step_time, 0.05, 5.0,
         0.05, tr(" s"), {0.001, apfm::kMaxParameterTimeS});
  addRow(QStringLiteral("lidar_noise_sigma"), tr("LiDAR noise σ"),
         &apfm::Parameters::lidar_noise_sigma, 0.0, 0.5, 0.005, tr(" m"),
         {0.0, apfm::kMaxParameterLengthM});
  for (Row& row : rows_) {
    auto* line = new QHBoxLayout;
    line->addWidget(row.slider, 1);
    line->addWidget(row.spin);
    form->addRow(row.spin->toolTip(), line);
  }
  showValues();
}

void ParametersPanel::addRow(const QString& name, const QString& label,
                             double apfm::Parameters::*member, double min, double max, double step,
                             const QString& unit, std::pair<double, double> allowed) {
  auto* spin = new QDoubleSpinBox(this);
  spin->setRange(allowed.first, allowed.second);
  spin->setSingleStep(step);
  spin->setDecimals(step < 0.01 ? 3 : 2);
  spin->setSuffix(unit);
  spin->setToolTip(label);
  spin->setObjectName(name);
  auto* slider = new QSlider(Qt::Horizontal, this);
  slider->setRange(0, kSliderSteps);
  slider->setToolTip(label);
  rows_.append(Row{name, member, spin, slider, min, max});
  const int index = static_cast<int>(rows_.size()) - 1;
  connect(spin, &QDoubleSpinBox::valueChanged, this,
          [this, index](double value) { setValue(rows_[index], value); });
  connect(slider, &QSlider::valueChanged, this, [this, index](int position) {
    const Row& row = rows_[index];
    setValue(rows_[index], row.min + (row.max - row.min) * position / kSliderSteps);
  });
}

void ParametersPanel::setValue(Row& row, double value) {
  if (updating_) return;
  updating_ = true;
  row.spin->setValue(value);
  params_.*row.member = row.spin->value();  // as shown, rounded to the box's decimals
  row.slider->setValue(sliderPosition(row, params_.*row.member));
  updating_ = false;
  emit parametersChanged(params_);
}

int ParametersPanel::sliderPosition(const Row& row, double value) {
  // Past the slider's span it rests at its end; the box shows the value itself.
  const double at = std::clamp((value - row.min) / (row.max - row.min), 0.0, 1.0);
  return static_cast<int>(std::lround(at * kSliderSteps));
}

void ParametersPanel::applyMethod() {
  if (updating_) return;
  const QString item = method_->currentData().toString();
  if (item == kApfItem) {
    params_.method = "apf";
  } else {
    params_.method = "apfm";
    params_.kernel = item.section(QLatin1Char(':'), 1).toStdString();
  }
  emit parametersChanged(params_);
}

void ParametersPanel::setParameters(const apfm::Parameters& params) {
  params_ = params;
  showValues();
}

QDoubleSpinBox* ParametersPanel::spinBox(const QString& name) const {
  for (const Row& row : rows_) {
    if (row.name == name) return row.spin;
  }
  return nullptr;
}

void ParametersPanel::showValues() {
  updating_ = true;
  for (Row& row : rows_) {
    const double value = params_.*row.member;
    row.spin->setValue(value);
    row.slider->setValue(sliderPosition(row, value));
  }
  const QString item = params_.method == "apf"
                           ? kApfItem
                           : QStringLiteral("apfm:") + QString::fromStdString(params_.kernel);
  const int index = method_->findData(item);
  if (index >= 0) method_->setCurrentIndex(index);
  updating_ = false;
}

}  // namespace apfm::plotter
