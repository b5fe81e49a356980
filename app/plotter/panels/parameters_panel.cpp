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
#include <string_view>

#include "apfm/error.h"
#include "apfm/method_registry.h"

namespace apfm::plotter {

namespace {
// Slider positions per parameter; fine enough to drag smoothly, coarse enough to stay cheap.
constexpr int kSliderSteps = 1000;
}  // namespace

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent), method_(new QComboBox(this)) {
  auto* form = new QFormLayout(this);
  form_ = form;
  // The registry's words; an exec planner comes from the command line (--method exec:...) and
  // is added when a run names one.
  for (const apfm::Method& m : apfm::methods()) {
    if (std::string_view(m.name) == "exec") continue;
    method_->addItem(QString::fromUtf8(m.description), QString::fromUtf8(m.name));
  }
  method_->setToolTip(
      tr("The method (the method registry: APFM kernels, APF, DWA, VFH+, Follow "
         "the Gap, exec planners)"));
  form->addRow(tr("Method"), method_);
  connect(method_, &QComboBox::currentIndexChanged, this, &ParametersPanel::applyMethod);

  addMethodRows();
  // The slider spans the usual values; the box takes every value the parameters allow
  // (Parameters::validate), so a run made with a 2 m/s speed shows 2 m/s, not the slider's end.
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
    row.line = line;
  }
  showValues();
}

void ParametersPanel::addMethodRows() {
  // The APFM's rows keep the ranges they always had; another method's parameter gets a range
  // from its bounds about its default.
  struct Shown {
    const char* name;
    double min, max, step;
  };
  static const Shown shown[] = {{"threshold", 0.05, 6.0, 0.05},
                                {"robot_width", 0.0, 1.0, 0.01},
                                {"range_max", 0.5, 12.0, 0.1},
                                {"gamma", 0.0, 30.0, 0.01}};
  for (const apfm::Method& m : apfm::methods()) {
    for (const apfm::MethodParameter& p : m.parameters) {
      if (spinBox(QString::fromUtf8(p.name))) continue;
      double lo = p.min,
             hi = std::min(p.max, std::max(4.0 * std::abs(p.default_value), p.min + 1.0));
      double step = (hi - lo) / 100.0;
      for (const Shown& s : shown) {
        if (std::string_view(s.name) == p.name) {
          lo = s.min;
          hi = s.max;
          step = s.step;
        }
      }
      const QString unit = *p.unit ? QStringLiteral(" ") + QString::fromUtf8(p.unit) : QString();
      // The slider spans the usual values, the box every value the registry's bounds allow.
      addRow(QString::fromUtf8(p.name),
             QString::fromUtf8(p.name) + QStringLiteral(": ") + QString::fromUtf8(p.description),
             nullptr, lo, hi, step, unit, {p.min, p.max}, &p);
    }
  }
}

void ParametersPanel::showMethodRows() {
  const apfm::Method* method = nullptr;
  try {
    method = &apfm::methodByName(apfm::methodWord(params_));
  } catch (const apfm::Error&) {
  }
  for (const Row& row : rows_) {
    if (!row.parameter) continue;
    bool own = false;
    if (method) {
      for (const apfm::MethodParameter& p : method->parameters) own = own || row.name == p.name;
    }
    if (row.line) form_->setRowVisible(row.line, own);
  }
}

double ParametersPanel::valueOf(const Row& row) const {
  if (row.parameter) return apfm::methodParameterValue(params_, *row.parameter);
  return params_.*row.member;
}

void ParametersPanel::store(const Row& row, double value) {
  if (row.parameter) {
    apfm::setMethodParameterValue(params_, *row.parameter, value);
  } else {
    params_.*row.member = value;
  }
}

void ParametersPanel::addRow(const QString& name, const QString& label,
                             double apfm::Parameters::*member, double min, double max, double step,
                             const QString& unit, std::pair<double, double> allowed,
                             const apfm::MethodParameter* parameter) {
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
  rows_.append(Row{name, member, parameter, spin, slider, min, max});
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
  store(row, row.spin->value());  // as shown, rounded to the box's decimals
  row.slider->setValue(sliderPosition(row, valueOf(row)));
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
  apfm::applyMethodWord(method_->currentData().toString().toStdString(), params_);
  showMethodRows();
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
    const double value = valueOf(row);
    row.spin->setValue(value);
    row.slider->setValue(sliderPosition(row, value));
  }
  const QString word = QString::fromStdString(apfm::methodWord(params_));
  if (method_->findData(word) < 0) method_->addItem(word, word);  // an exec planner's
  method_->setCurrentIndex(method_->findData(word));
  showMethodRows();
  updating_ = false;
}

}  // namespace apfm::plotter
