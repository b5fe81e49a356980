#pragma once

#include <QList>
#include <QWidget>
#include <utility>

#include "apfm/method_registry.h"
#include "apfm/parameters.h"

class QComboBox;
class QFormLayout;
class QLayout;
class QDoubleSpinBox;
class QSlider;

namespace apfm::plotter {

/// Edits the parameters of the method, the loop and the simulated LiDAR: the method (the method
/// registry's words) and the chosen method's own parameters (the registry's rows: the APFM's
/// threshold, robot width, range and gamma, DWA's accelerations, ...), then goal direction,
/// speed, step time and LiDAR noise. Every edit
/// (each slider position while dragging) emits parametersChanged at once, so the plots can follow.
class ParametersPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ParametersPanel(QWidget* parent = nullptr);

  const apfm::Parameters& parameters() const { return params_; }
  /// Shows `params` without emitting parametersChanged.
  void setParameters(const apfm::Parameters& params);
  /// The spin box of a double parameter, by its name in parameter files (tests, shortcuts).
  QDoubleSpinBox* spinBox(const QString& name) const;
  QComboBox* methodBox() const { return method_; }

 signals:
  void parametersChanged(const apfm::Parameters& params);

 private:
  struct Row {
    QString name;
    double apfm::Parameters::*member;        ///< a loop parameter's, or nullptr
    const apfm::MethodParameter* parameter;  ///< a method's parameter, or nullptr
    QDoubleSpinBox* spin;
    QSlider* slider;
    double min;
    double max;
    QLayout* line = nullptr;  ///< the form's row (slider and box), hidden with the method
  };

  void addRow(const QString& name, const QString& label, double apfm::Parameters::*member,
              double min, double max, double step, const QString& unit,
              std::pair<double, double> allowed, const apfm::MethodParameter* parameter = nullptr);
  /// The slider's position for `value`, at its end for values past its span.
  static int sliderPosition(const Row& row, double value);
  /// The registry's parameters of every method, one row each (hidden unless the method is
  /// chosen).
  void addMethodRows();
  void showMethodRows();
  double valueOf(const Row& row) const;
  void store(const Row& row, double value);
  void showValues();
  void setValue(Row& row, double value);
  void applyMethod();

  apfm::Parameters params_;
  QList<Row> rows_;
  QComboBox* method_;
  QFormLayout* form_ = nullptr;
  bool updating_ = false;
};

}  // namespace apfm::plotter
