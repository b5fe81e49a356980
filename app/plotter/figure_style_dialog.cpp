#include "figure_style_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFontComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <exception>

#include "apfm/json_file.h"
#include "error_line.h"

namespace apfm::plotter {

namespace {

QDoubleSpinBox* spin(double min, double max, double step, const QString& suffix, QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(min, max);
  box->setSingleStep(step);
  box->setDecimals(step < 1.0 ? 2 : 1);
  box->setSuffix(suffix);
  return box;
}

}  // namespace

FigureStyle FigureStyleDialog::shipped(const QString& name) {
  if (name == QLatin1String("screen")) return FigureStyle::screen();
  const QString resource = QStringLiteral(":/apfm/styles/%1.json").arg(name);
  QFile file(resource);
  if (!file.open(QIODevice::ReadOnly)) return FigureStyle::screen();
  const std::string source = name.toStdString() + ".json";
  return FigureStyle::fromJson(apfm::parseJsonText(file.readAll().toStdString(), source), source,
                               FigureStyle{});
}

FigureStyleDialog::FigureStyleDialog(const FigureStyle& style, QWidget* parent)
    : QDialog(parent), base_(style) {
  setWindowTitle(tr("Figure Style"));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  layout->addLayout(form);

  preset_ = new QComboBox(this);
  preset_->addItem(tr("(as below)"));
  for (const char* name : {"screen", "paper", "slides"})
    preset_->addItem(QString::fromLatin1(name));
  preset_->setToolTip(tr("Start from a shipped style (samples/styles)"));
  form->addRow(tr("Start from:"), preset_);
  connect(preset_, &QComboBox::activated, this, [this](int index) {
    if (index > 0) {
      base_ = shipped(preset_->itemText(index));
      showStyle(base_);
    }
  });

  family_ = new QFontComboBox(this);
  form->addRow(tr("Font:"), family_);
  title_pt_ = spin(4, 48, 0.5, tr(" pt"), this);
  label_pt_ = spin(4, 48, 0.5, tr(" pt"), this);
  tick_pt_ = spin(4, 48, 0.5, tr(" pt"), this);
  legend_pt_ = spin(4, 48, 0.5, tr(" pt"), this);
  form->addRow(tr("Titles:"), title_pt_);
  form->addRow(tr("Axis titles:"), label_pt_);
  form->addRow(tr("Tick labels:"), tick_pt_);
  form->addRow(tr("Legend:"), legend_pt_);
  field_width_pt_ = spin(0.1, 10, 0.1, tr(" pt"), this);
  field_width_pt_->setToolTip(tr("Line width of the three fields (the total keeps its extra)"));
  form->addRow(tr("Field lines:"), field_width_pt_);
  marker_every_ = new QSpinBox(this);
  marker_every_->setRange(0, 1000);
  marker_every_->setSpecialValueText(tr("none"));
  marker_every_->setToolTip(tr("A marker every N points of each field; none draws lines only"));
  form->addRow(tr("Markers every:"), marker_every_);
  legend_ = new QComboBox(this);
  for (const char* place : {"top", "bottom", "left", "right", "none"}) {
    legend_->addItem(QString::fromLatin1(place));
  }
  form->addRow(tr("Legend place:"), legend_);
  grid_ = new QCheckBox(tr("Grid"), this);
  titles_ = new QCheckBox(tr("Chart titles"), this);
  theme_colors_ = new QCheckBox(tr("Theme colours (else the style's palette on white)"), this);
  form->addRow(QString(), grid_);
  form->addRow(QString(), titles_);
  form->addRow(QString(), theme_colors_);
  magnitude_auto_ = new QCheckBox(tr("auto"), this);
  magnitude_max_ = spin(0.001, 1e9, 1, QString(), this);
  auto* magnitude = new QHBoxLayout;
  magnitude->addWidget(magnitude_auto_);
  magnitude->addWidget(new QLabel(tr("or 0 to"), this));
  magnitude->addWidget(magnitude_max_);
  form->addRow(tr("Forces axis:"), magnitude);
  connect(magnitude_auto_, &QCheckBox::toggled, magnitude_max_, &QWidget::setDisabled);
  width_mm_ = spin(0, 2000, 1, tr(" mm"), this);
  height_mm_ = spin(0, 2000, 1, tr(" mm"), this);
  width_mm_->setSpecialValueText(tr("--size"));
  height_mm_->setSpecialValueText(tr("--size"));
  auto* size = new QHBoxLayout;
  size->addWidget(width_mm_);
  size->addWidget(new QLabel(QStringLiteral("×"), this));
  size->addWidget(height_mm_);
  form->addRow(tr("Figure size:"), size);

  problem_ = new QLabel(this);
  problem_->setWordWrap(true);
  problem_->hide();
  layout->addWidget(problem_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  QPushButton* load = buttons->addButton(tr("Load…"), QDialogButtonBox::ActionRole);
  QPushButton* save = buttons->addButton(tr("Save as…"), QDialogButtonBox::ActionRole);
  connect(load, &QPushButton::clicked, this, &FigureStyleDialog::loadFile);
  connect(save, &QPushButton::clicked, this, &FigureStyleDialog::saveFile);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  showStyle(style);
}

void FigureStyleDialog::showStyle(const FigureStyle& style) {
  family_->setCurrentFont(QFont(style.font_family));
  title_pt_->setValue(style.title_pt);
  label_pt_->setValue(style.label_pt);
  tick_pt_->setValue(style.tick_pt);
  legend_pt_->setValue(style.legend_pt);
  field_width_pt_->setValue(style.repulsive.width_pt);
  marker_every_->setValue(style.marker_every);
  legend_->setCurrentIndex(static_cast<int>(style.legend));
  grid_->setChecked(style.grid);
  titles_->setChecked(style.titles);
  theme_colors_->setChecked(style.theme_colors);
  magnitude_auto_->setChecked(!style.forces_magnitude.max);
  magnitude_max_->setValue(style.forces_magnitude.max.value_or(100.0));
  magnitude_max_->setDisabled(!style.forces_magnitude.max);
  width_mm_->setValue(style.width_mm);
  height_mm_->setValue(style.height_mm);
}

FigureStyle FigureStyleDialog::style() const {
  FigureStyle out = base_;
  out.font_family = family_->currentFont().family();
  out.title_pt = title_pt_->value();
  out.label_pt = label_pt_->value();
  out.tick_pt = tick_pt_->value();
  out.legend_pt = legend_pt_->value();
  // The fields keep their widths relative to each other (the total drawn heavier).
  const double scale = field_width_pt_->value() / base_.repulsive.width_pt;
  for (FigureStyle::Line* line : {&out.repulsive, &out.attractive, &out.total}) {
    line->width_pt *= scale;
  }
  out.marker_every = marker_every_->value();
  out.legend = static_cast<FigureStyle::LegendPlace>(legend_->currentIndex());
  out.grid = grid_->isChecked();
  out.titles = titles_->isChecked();
  out.theme_colors = theme_colors_->isChecked();
  out.forces_magnitude = magnitude_auto_->isChecked()
                             ? FigureStyle::Range{}
                             : FigureStyle::Range{0.0, magnitude_max_->value()};
  const bool sized = width_mm_->value() > 0.0 && height_mm_->value() > 0.0;
  out.width_mm = sized ? width_mm_->value() : 0.0;
  out.height_mm = sized ? height_mm_->value() : 0.0;
  return out;
}

void FigureStyleDialog::loadFile() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load figure style"), QString(),
                                                    tr("Figure styles (*.json)"));
  if (path.isEmpty()) return;
  try {
    base_ = FigureStyle::readFile(path);
    showStyle(base_);
    problem_->hide();
  } catch (const std::exception& error) {
    // The fields keep the style they showed.
    problem_->setText(errorLine(QString::fromStdString(error.what())));
    problem_->show();
  }
}

void FigureStyleDialog::saveFile() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save figure style"), QString(),
                                                    tr("Figure styles (*.json)"));
  if (path.isEmpty()) return;
  try {
    apfm::writeFileAtomic(path.toStdString(), style().toJson().dump(2) + "\n");
    problem_->hide();
  } catch (const std::exception& error) {
    problem_->setText(errorLine(QString::fromStdString(error.what())));
    problem_->show();
  }
}

}  // namespace apfm::plotter
