#pragma once

#include <QDialog>

#include "figure_style.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFontComboBox;
class QLabel;
class QSpinBox;

namespace apfm::plotter {

/// File → Figure Style: the style the panels draw with (and that a report or an export made from
/// the window would use), started from one of the shipped styles or a style file, its common
/// values editable, loaded from and saved to JSON (`--style FILE.json` takes the same file).
class FigureStyleDialog : public QDialog {
  Q_OBJECT

 public:
  explicit FigureStyleDialog(const FigureStyle& style, QWidget* parent = nullptr);

  /// The style as the dialog shows it now.
  FigureStyle style() const;
  /// The shipped styles (samples/styles, built into the program): screen, paper, slides.
  static FigureStyle shipped(const QString& name);

 private:
  void showStyle(const FigureStyle& style);
  void loadFile();
  void saveFile();

  FigureStyle base_;  ///< what the fields do not show (palette, page, dashes) comes from here
  QComboBox* preset_;
  QLabel* problem_;
  QFontComboBox* family_;
  QDoubleSpinBox* title_pt_;
  QDoubleSpinBox* label_pt_;
  QDoubleSpinBox* tick_pt_;
  QDoubleSpinBox* legend_pt_;
  QDoubleSpinBox* field_width_pt_;
  QSpinBox* marker_every_;
  QComboBox* legend_;
  QCheckBox* grid_;
  QCheckBox* titles_;
  QCheckBox* theme_colors_;
  QCheckBox* magnitude_auto_;
  QDoubleSpinBox* magnitude_max_;
  QDoubleSpinBox* width_mm_;
  QDoubleSpinBox* height_mm_;
};

}  // namespace apfm::plotter
