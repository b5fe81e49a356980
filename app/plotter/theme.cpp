#include "theme.h"

#include <QApplication>
#include <QStyleFactory>
#include <iterator>

namespace apfm::plotter {

Theme Theme::light() {
  Theme t;
  t.kind = Kind::Light;
  t.palette = QPalette(QColor(0xf3, 0xf4, 0xf6));
  t.palette.setColor(QPalette::Base, Qt::white);
  t.palette.setColor(QPalette::AlternateBase, QColor(0xee, 0xf1, 0xf5));
  t.palette.setColor(QPalette::Highlight, QColor(0x2f, 0x6f, 0xd6));
  t.palette.setColor(QPalette::HighlightedText, Qt::white);
  t.palette.setColor(QPalette::ToolTipBase, QColor(0xff, 0xfd, 0xe8));
  t.palette.setColor(QPalette::ToolTipText, Qt::black);
  t.plot_background = Qt::white;
  t.plot_area = Qt::white;
  t.text = QColor(0x20, 0x24, 0x2c);
  t.grid = QColor(0xe1, 0xe4, 0xea);
  t.axis = QColor(0x8a, 0x91, 0x9c);
  t.scan = QColor(0x1f, 0x4e, 0x9c);
  t.threshold = QColor(0x55, 0x55, 0x55);
  t.obstacle_fill = QColor(0xe4, 0x3d, 0x30, 70);
  t.obstacle_points = QColor(0xd0, 0x2a, 0x1e);
  t.repulsive = QColor(0xd6, 0x45, 0x1f);
  t.attractive = QColor(0x2e, 0x8b, 0x3e);
  t.total = QColor(0x2f, 0x5f, 0xc4);
  t.safe = QColor(0x8e, 0x24, 0xaa);
  t.wall = QColor(0x3a, 0x3f, 0x47);
  t.room_floor = QColor(0xfa, 0xfa, 0xf7);
  t.shape_fill = QColor(0x9a, 0xa3, 0xad);
  t.path = QColor(0x2f, 0x5f, 0xc4);
  t.heading = QColor(0xe0, 0x8a, 0x00);
  t.robot = QColor(0x20, 0x24, 0x2c);
  t.rays = QColor(0x2e, 0x8b, 0x3e, 60);
  return t;
}

Theme Theme::dark() {
  Theme t;
  t.kind = Kind::Dark;
  const QColor window(0x23, 0x26, 0x2c);
  t.palette = QPalette(window);
  t.palette.setColor(QPalette::Window, window);
  t.palette.setColor(QPalette::WindowText, QColor(0xe6, 0xe8, 0xeb));
  t.palette.setColor(QPalette::Base, QColor(0x1b, 0x1d, 0x22));
  t.palette.setColor(QPalette::AlternateBase, QColor(0x2a, 0x2e, 0x35));
  t.palette.setColor(QPalette::Text, QColor(0xe6, 0xe8, 0xeb));
  t.palette.setColor(QPalette::Button, QColor(0x2f, 0x33, 0x3a));
  t.palette.setColor(QPalette::ButtonText, QColor(0xe6, 0xe8, 0xeb));
  t.palette.setColor(QPalette::BrightText, Qt::white);
  t.palette.setColor(QPalette::Highlight, QColor(0x4c, 0x8d, 0xf0));
  t.palette.setColor(QPalette::HighlightedText, Qt::black);
  t.palette.setColor(QPalette::ToolTipBase, QColor(0x33, 0x37, 0x3f));
  t.palette.setColor(QPalette::ToolTipText, QColor(0xe6, 0xe8, 0xeb));
  t.palette.setColor(QPalette::PlaceholderText, QColor(0x9a, 0xa0, 0xa8));
  t.palette.setColor(QPalette::Link, QColor(0x7a, 0xb0, 0xff));
  t.palette.setColor(QPalette::Disabled, QPalette::Text, QColor(0x80, 0x84, 0x8c));
  t.palette.setColor(QPalette::Disabled, QPalette::ButtonText, QColor(0x80, 0x84, 0x8c));
  t.palette.setColor(QPalette::Disabled, QPalette::WindowText, QColor(0x80, 0x84, 0x8c));
  t.plot_background = QColor(0x1b, 0x1d, 0x22);
  t.plot_area = QColor(0x1b, 0x1d, 0x22);
  t.text = QColor(0xe6, 0xe8, 0xeb);
  t.grid = QColor(0x34, 0x38, 0x40);
  t.axis = QColor(0x8a, 0x91, 0x9c);
  t.scan = QColor(0x6c, 0xb4, 0xff);
  t.threshold = QColor(0xc8, 0xc8, 0xc8);
  t.obstacle_fill = QColor(0xff, 0x5a, 0x4a, 80);
  t.obstacle_points = QColor(0xff, 0x6b, 0x5b);
  t.repulsive = QColor(0xff, 0x7a, 0x45);
  t.attractive = QColor(0x6f, 0xd0, 0x7c);
  t.total = QColor(0x6c, 0xb4, 0xff);
  t.safe = QColor(0xe0, 0x8b, 0xff);
  t.wall = QColor(0xd0, 0xd4, 0xda);
  t.room_floor = QColor(0x26, 0x29, 0x30);
  t.shape_fill = QColor(0x6a, 0x72, 0x7d);
  t.path = QColor(0x6c, 0xb4, 0xff);
  t.heading = QColor(0xff, 0xb3, 0x3b);
  t.robot = QColor(0xf0, 0xf2, 0xf5);
  t.rays = QColor(0x6f, 0xd0, 0x7c, 60);
  return t;
}

Theme Theme::byName(const QString& name) {
  return name.compare(QLatin1String("dark"), Qt::CaseInsensitive) == 0 ? dark() : light();
}

void Theme::applyToApplication() const {
  if (QStyle* fusion = QStyleFactory::create(QStringLiteral("Fusion"))) {
    QApplication::setStyle(fusion);
  }
  QApplication::setPalette(palette);
}

QColor Theme::runColour(int run) {
  // Okabe & Ito (2008), without black and yellow, which vanish on one of the two backgrounds.
  static const QColor kColours[] = {QColor(0x00, 0x72, 0xB2), QColor(0xD5, 0x5E, 0x00),
                                    QColor(0x00, 0x9E, 0x73), QColor(0xCC, 0x79, 0xA7),
                                    QColor(0xE6, 0x9F, 0x00), QColor(0x56, 0xB4, 0xE9)};
  const int n = static_cast<int>(std::size(kColours));
  return kColours[((run % n) + n) % n];
}

}  // namespace apfm::plotter
