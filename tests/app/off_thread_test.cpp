#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QImage>
#include <QLineSeries>
#include <QPainter>
#include <QPicture>
#include <QSemaphore>
#include <QTest>
#include <QThread>
#include <QThreadPool>
#include <QValueAxis>
#include <atomic>

#include "background_pool.h"
#include "panels/off_thread_painter.h"
#include "panels/off_thread_path_item.h"
#include "panels/off_thread_series_item.h"
#include "test_support.h"

namespace apfm::plotter {

namespace {

/// A star of `spikes` thin spikes around (100, 100): what a noisy LiDAR fan looks like.
QPainterPath star(int spikes) {
  QPolygonF polygon;
  for (int i = 0; i < spikes; ++i) {
    const double a = 2.0 * M_PI * i / spikes;
    const double r = i % 2 == 0 ? 90.0 : 7.0 + (i % 7);
    polygon.append(QPointF(100.0 + r * std::cos(a), 100.0 + r * std::sin(a)));
  }
  QPainterPath path;
  path.addPolygon(polygon);
  path.closeSubpath();
  return path;
}

QImage blank(int w, int h) {
  QImage image(w, h, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  return image;
}

/// The largest difference of one colour channel between two images of the same size.
int maxChannelDifference(const QImage& a, const QImage& b) {
  int worst = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y);
      const QRgb q = b.pixel(x, y);
      worst = std::max({worst, std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)),
                        std::abs(qBlue(p) - qBlue(q))});
    }
  }
  return worst;
}

/// Paints a black 5 px square at (10, 10) on `image` through an OffThreadPainter; returns the
/// thread the drawing ran on.
QThread* paintSquare(QImage& image) {
  QPainter p(&image);
  QThread* drew_on = nullptr;
  OffThreadPainter painter;
  painter.paint(&p, QRectF(0, 0, 50, 50), 0.0, [&](QPainter& q) {
    drew_on = QThread::currentThread();
    q.fillRect(QRectF(10, 10, 5, 5), Qt::black);
  });
  return drew_on;
}

/// Holds every thread of Qt's global pool until released.
class PoolBlocker {
 public:
  PoolBlocker() {
    QThreadPool* pool = QThreadPool::globalInstance();
    count_ = pool->maxThreadCount();
    for (int i = 0; i < count_; ++i) {
      pool->start([this] {
        started_.release();
        release_.acquire();
      });
    }
    started_.acquire(count_);
  }
  ~PoolBlocker() {
    release_.release(count_);
    QThreadPool::globalInstance()->waitForDone();
  }

 private:
  int count_ = 0;
  QSemaphore started_;
  QSemaphore release_;
};

}  // namespace

/// The panels' off-thread drawing: the same pixels as drawing directly, on a thread of Qt's pool
/// when one is free and on the caller's otherwise, vector devices untouched; and the series item
/// drawing series where Qt Charts would, listed in the legend.
class OffThreadTest : public QObject {
  Q_OBJECT

 private slots:
  void samePixelsAsDrawingDirectly_data();
  void samePixelsAsDrawingDirectly();
  void drawsOnAPoolThreadWhenOneIsFree();
  void drawsOnTheCallerWhenThePoolIsBusy();
  void vectorDevicesGetTheDrawingItself();
  void clipsToTheBoundsAndThePainter();
  void sharedPaintersEachDrawTheirOwn();
  void backgroundJobsHaveTheirOwnPool();
  void pathItemBoundsNeedNoStroke();
  void thinnedTrackLooksTheSame();
  void aPathItemRedrawsOnlyWhatChanged();
  void seriesItemDrawsWhereQtChartsWould();
  void seriesItemDrawsAreasAsBands();
  void seriesItemFollowsTheAxesAndVisibility();
  void seriesItemSeriesAreListed();
};

void OffThreadTest::samePixelsAsDrawingDirectly_data() {
  QTest::addColumn<bool>("antialiased");
  QTest::addColumn<double>("scale");
  QTest::newRow("antialiased") << true << 1.0;
  QTest::newRow("aliased") << false << 1.0;
  QTest::newRow("scaled and turned") << true << 1.7;
}

void OffThreadTest::samePixelsAsDrawingDirectly() {
  QFETCH(bool, antialiased);
  QFETCH(double, scale);
  const QPainterPath path = star(181);
  const auto draw = [&](QPainter& p) {
    p.setPen(QPen(QColor(20, 90, 200), 1.0));
    p.setBrush(QColor(30, 160, 60, 90));
    p.drawPath(path);
  };
  const auto setUp = [&](QPainter& p) {
    p.setRenderHint(QPainter::Antialiasing, antialiased);
    p.translate(13.25, 7.5);
    p.scale(scale, scale);
    if (scale != 1.0) p.rotate(12.0);
  };
  QImage direct = blank(360, 360);
  {
    QPainter p(&direct);
    setUp(p);
    draw(p);
  }
  QImage pooled = blank(360, 360);
  OffThreadPainter painter;
  {
    QPainter p(&pooled);
    setUp(p);
    painter.paint(&p, path.controlPointRect(), 2.0, draw);
  }
  QVERIFY(inkPixels(direct, direct.rect(), Qt::white) > 2000);
  // One blend of premultiplied colours rounds by a step or two.
  QVERIFY2(maxChannelDifference(direct, pooled) <= 3,
           qPrintable(QString::number(maxChannelDifference(direct, pooled))));
  // A second paint reuses the image: nothing of the first is left over.
  {
    QPainter p(&pooled);
    p.fillRect(pooled.rect(), Qt::white);
    setUp(p);
    painter.paint(&p, path.controlPointRect(), 2.0, draw);
  }
  QVERIFY(maxChannelDifference(direct, pooled) <= 3);
}

void OffThreadTest::drawsOnAPoolThreadWhenOneIsFree() {
  QThreadPool::globalInstance()->waitForDone();
  QImage image = blank(50, 50);
  QThread* drew_on = paintSquare(image);
  QVERIFY(drew_on != nullptr);
  QVERIFY(drew_on != QThread::currentThread());
  QVERIFY(QThreadPool::globalInstance()->contains(drew_on));
  QCOMPARE(image.pixelColor(12, 12), QColor(Qt::black));
  QCOMPARE(image.pixelColor(30, 30), QColor(Qt::white));
}

void OffThreadTest::drawsOnTheCallerWhenThePoolIsBusy() {
  const PoolBlocker busy;
  QImage image = blank(50, 50);
  QCOMPARE(paintSquare(image), QThread::currentThread());
  QCOMPARE(image.pixelColor(12, 12), QColor(Qt::black));
}

void OffThreadTest::vectorDevicesGetTheDrawingItself() {
  QPicture picture;
  QPainter p(&picture);
  QVERIFY(!OffThreadPainter::isRaster(&p));
  QPainter* drawn_with = nullptr;
  OffThreadPainter painter;
  painter.paint(&p, QRectF(0, 0, 50, 50), 0.0, [&](QPainter& q) {
    drawn_with = &q;
    q.drawLine(QPointF(0, 0), QPointF(40, 40));
  });
  p.end();
  QCOMPARE(drawn_with, &p);
  QVERIFY(!picture.isNull());
}

void OffThreadTest::clipsToTheBoundsAndThePainter() {
  QImage image = blank(100, 100);
  QPainter p(&image);
  p.setClipRect(QRect(0, 0, 60, 100));
  OffThreadPainter painter;
  // Bounds (10..50) plus 2 px of pad: the rest of the drawing is cut, and so is what lies
  // beyond the painter's clip.
  painter.paint(&p, QRectF(10, 10, 40, 40), 2.0,
                [](QPainter& q) { q.fillRect(QRectF(0, 0, 100, 100), Qt::black); });
  p.end();
  QCOMPARE(image.pixelColor(30, 30), QColor(Qt::black));
  QCOMPARE(image.pixelColor(9, 30), QColor(Qt::black));   // within the pad
  QCOMPARE(image.pixelColor(5, 30), QColor(Qt::white));   // beyond it
  QCOMPARE(image.pixelColor(30, 70), QColor(Qt::white));  // below the bounds
  QCOMPARE(image.pixelColor(70, 30), QColor(Qt::white));  // beyond the clip and bounds
}

void OffThreadTest::sharedPaintersEachDrawTheirOwn() {
  // Two charts' painters share one image: each paint is its own drawing, whatever size the
  // other left the image at, and "unchanged" never blits the other's drawing.
  OffThreadPainter big(OffThreadPainter::Buffer::Shared);
  OffThreadPainter small(OffThreadPainter::Buffer::Shared);
  QImage first = blank(200, 120);
  {
    QPainter p(&first);
    big.paint(&p, QRectF(0, 0, 200, 120), 0.0,
              [](QPainter& q) { q.fillRect(QRectF(100, 20, 80, 80), Qt::red); });
  }
  QImage second = blank(60, 60);
  {
    QPainter p(&second);
    small.paint(&p, QRectF(0, 0, 60, 60), 0.0,
                [](QPainter& q) { q.fillRect(QRectF(5, 5, 10, 10), Qt::blue); });
  }
  QCOMPARE(first.pixelColor(150, 60), QColor(Qt::red));
  QCOMPARE(first.pixelColor(10, 10), QColor(Qt::white));
  QCOMPARE(second.pixelColor(8, 8), QColor(Qt::blue));
  // Nothing of the big painter's red square is left in the small one's drawing.
  QCOMPARE(inkPixels(second, second.rect(), Qt::white), 100);
  QImage again = blank(200, 120);
  {
    QPainter p(&again);
    big.paint(
        &p, QRectF(0, 0, 200, 120), 0.0,
        [](QPainter& q) { q.fillRect(QRectF(0, 0, 20, 20), Qt::green); }, true);
  }
  QCOMPARE(again.pixelColor(10, 10), QColor(Qt::green));
  QCOMPARE(again.pixelColor(150, 60), QColor(Qt::white));
}

void OffThreadTest::backgroundJobsHaveTheirOwnPool() {
  QVERIFY(backgroundPool() != nullptr);
  QVERIFY(backgroundPool() != QThreadPool::globalInstance());
  QCOMPARE(backgroundPool(), backgroundPool());
  QVERIFY(backgroundPool()->maxThreadCount() >= 2);
}

void OffThreadTest::pathItemBoundsNeedNoStroke() {
  OffThreadPathItem item;
  QPainterPath path;
  path.moveTo(0, 0);
  path.lineTo(10, 5);
  item.setPath(path);
  QPen cosmetic(Qt::black, 3.0);
  cosmetic.setCosmetic(true);
  item.setPen(cosmetic);
  QCOMPARE(item.boundingRect(), QRectF(0, 0, 10, 5));
  item.setPen(QPen(Qt::black, 2.0));
  QCOMPARE(item.boundingRect(), QRectF(-1, -1, 12, 7));
  QCOMPARE(item.shape(), path);
}

void OffThreadTest::aPathItemRedrawsOnlyWhatChanged() {
  OffThreadPathItem item;
  QPainterPath left;
  left.addRect(10, 10, 20, 20);
  QPainterPath right;
  right.addRect(60, 10, 20, 20);
  item.setPen(Qt::NoPen);
  item.setBrush(Qt::black);
  const auto paintOnce = [&item] {
    QImage image = blank(100, 50);
    QPainter p(&image);
    item.paint(&p, nullptr, nullptr);
    return image;
  };
  item.setPath(left);
  QImage image = paintOnce();
  QCOMPARE(image.pixelColor(20, 20), QColor(Qt::black));
  // Painted again unchanged (the cached image), then with a new path, a new brush, a new place.
  image = paintOnce();
  QCOMPARE(image.pixelColor(20, 20), QColor(Qt::black));
  item.setPath(right);
  image = paintOnce();
  QCOMPARE(image.pixelColor(20, 20), QColor(Qt::white));
  QCOMPARE(image.pixelColor(70, 20), QColor(Qt::black));
  item.setBrush(Qt::blue);
  QCOMPARE(paintOnce().pixelColor(70, 20), QColor(Qt::blue));
  QImage moved = blank(100, 50);
  {
    QPainter p(&moved);
    p.translate(-50, 0);
    item.paint(&p, nullptr, nullptr);
  }
  QCOMPARE(moved.pixelColor(20, 20), QColor(Qt::blue));
  QCOMPARE(moved.pixelColor(70, 20), QColor(Qt::white));
}

void OffThreadTest::thinnedTrackLooksTheSame() {
  // A spiral of 20,000 points, many to a pixel: a long run's track.
  QPainterPath track;
  for (int i = 0; i < 20000; ++i) {
    const double t = i * 0.002;
    const QPointF p(150.0 + (10.0 + 3.0 * t) * std::cos(t), 150.0 + (10.0 + 3.0 * t) * std::sin(t));
    if (i == 0) {
      track.moveTo(p);
    } else {
      track.lineTo(p);
    }
  }
  QPen pen(QColor(200, 40, 40), 2.0);
  pen.setCosmetic(true);
  QImage direct = blank(300, 300);
  {
    QPainter p(&direct);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(pen);
    p.drawPath(track);
  }
  OffThreadPathItem item;
  item.setPath(track);
  item.setPen(pen);
  item.setThinnedOnScreen(true);
  QImage thinned = blank(300, 300);
  {
    QPainter p(&thinned);
    p.setRenderHint(QPainter::Antialiasing);
    item.paint(&p, nullptr, nullptr);
  }
  const int ink = inkPixels(direct, direct.rect(), Qt::white);
  QVERIFY(ink > 3000);
  int differing = 0;
  for (int y = 0; y < 300; ++y) {
    for (int x = 0; x < 300; ++x) {
      const QColor a = direct.pixelColor(x, y);
      const QColor b = thinned.pixelColor(x, y);
      if (std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) > 80) ++differing;
    }
  }
  QVERIFY2(differing * 100 < ink, qPrintable(QStringLiteral("%1 of %2").arg(differing).arg(ink)));
}

namespace {

/// A 400x300 chart with value axes [0, 10] x [0, 10] and `series` drawn by its series item.
struct ItemChart {
  QChart* chart = new QChart;
  QChartView view{chart};
  QValueAxis* x = new QValueAxis;
  QValueAxis* y = new QValueAxis;
  OffThreadSeriesItem* item = new OffThreadSeriesItem(chart);

  ItemChart() {
    chart->legend()->hide();
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    x->setRange(0, 10);
    y->setRange(0, 10);
    view.resize(400, 300);
    view.show();
  }
  QImage grab() {
    QCoreApplication::processEvents();
    return view.grab().toImage().convertToFormat(QImage::Format_RGB32);
  }
  QPoint at(double vx, double vy) const {
    const QRectF area = chart->plotArea();
    return QPointF(area.left() + area.width() * vx / 10.0,
                   area.bottom() - area.height() * vy / 10.0)
        .toPoint();
  }
};

bool near(const QColor& a, const QColor& b, int tolerance = 40) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

}  // namespace

void OffThreadTest::seriesItemDrawsWhereQtChartsWould() {
  ItemChart c;
  auto* line = new QLineSeries;
  line->setPen(QPen(QColor(220, 20, 20), 3.0));
  line->replace({QPointF(0, 5), QPointF(10, 5)});
  c.item->add(line, c.x, c.y);
  QVERIFY(line->chart() == nullptr);
  const QImage image = c.grab();
  QVERIFY(near(image.pixelColor(c.at(5, 5)), QColor(220, 20, 20)));
  QVERIFY(!near(image.pixelColor(c.at(5, 2)), QColor(220, 20, 20)));

  // The same line drawn by Qt Charts lands on the same pixels.
  ItemChart reference;
  auto* qt_line = new QLineSeries;
  qt_line->setPen(QPen(QColor(220, 20, 20), 3.0));
  qt_line->replace({QPointF(0, 5), QPointF(10, 5)});
  reference.chart->addSeries(qt_line);
  qt_line->attachAxis(reference.x);
  qt_line->attachAxis(reference.y);
  const QImage qt_image = reference.grab();
  QCOMPARE(qt_image.size(), image.size());
  int differing = 0;
  for (int x = c.at(1, 5).x(); x < c.at(9, 5).x(); ++x) {
    for (int y = c.at(0, 6).y(); y < c.at(0, 4).y(); ++y) {
      if (!near(qt_image.pixelColor(x, y), image.pixelColor(x, y), 60)) ++differing;
    }
  }
  QCOMPARE(differing, 0);
}

void OffThreadTest::seriesItemDrawsAreasAsBands() {
  ItemChart c;
  // An area series does not own its edges: the item (which owns the area) does here.
  auto* upper = new QLineSeries(c.item);
  auto* lower = new QLineSeries(c.item);
  // Two bands, [1, 3] and [6, 7], full height: the shape of the scan panel's obstacle spans.
  upper->replace({QPointF(0, 0), QPointF(1, 0), QPointF(1, 10), QPointF(3, 10), QPointF(3, 0),
                  QPointF(6, 0), QPointF(6, 10), QPointF(7, 10), QPointF(7, 0), QPointF(10, 0)});
  lower->replace({QPointF(0, 0), QPointF(10, 0)});
  auto* area = new QAreaSeries(upper, lower);
  area->setPen(Qt::NoPen);
  area->setBrush(QColor(0, 0, 200));
  c.item->add(area, c.x, c.y);
  const QImage image = c.grab();
  for (double vx : {1.5, 2.5, 6.5}) {
    QVERIFY2(near(image.pixelColor(c.at(vx, 5)), QColor(0, 0, 200)),
             qPrintable(QString::number(vx)));
  }
  for (double vx : {0.5, 4.5, 8.5}) {
    QVERIFY2(!near(image.pixelColor(c.at(vx, 5)), QColor(0, 0, 200)),
             qPrintable(QString::number(vx)));
  }
}

void OffThreadTest::seriesItemFollowsTheAxesAndVisibility() {
  ItemChart c;
  auto* line = new QLineSeries;
  line->setPen(QPen(QColor(220, 20, 20), 3.0));
  line->replace({QPointF(0, 5), QPointF(10, 5)});
  c.item->add(line, c.x, c.y);
  QVERIFY(near(c.grab().pixelColor(c.at(5, 5)), QColor(220, 20, 20)));
  // Zoomed to [0, 20] on y, the line moves to a quarter of the height.
  c.y->setRange(0, 20);
  QImage image = c.grab();
  QVERIFY(!near(image.pixelColor(c.at(5, 5)), QColor(220, 20, 20)));
  QVERIFY(near(image.pixelColor(c.at(5, 2.5)), QColor(220, 20, 20)));
  // A reversed axis and a replaced series are followed too.
  c.y->setRange(0, 10);
  c.y->setReverse(true);
  line->replace({QPointF(0, 2), QPointF(10, 2)});
  image = c.grab();
  QVERIFY(near(image.pixelColor(c.at(5, 8)), QColor(220, 20, 20)));
  line->setVisible(false);
  QVERIFY(!near(c.grab().pixelColor(c.at(5, 8)), QColor(220, 20, 20)));
}

void OffThreadTest::seriesItemSeriesAreListed() {
  ItemChart c;
  auto* own = new QLineSeries;
  own->setName(QStringLiteral("threshold"));
  c.chart->addSeries(own);
  auto* drawn = new QLineSeries;
  drawn->setName(QStringLiteral("scan"));
  auto* second = new QLineSeries;
  second->setName(QStringLiteral("total"));
  c.item->add(drawn, c.x, c.y);
  c.item->add(second, c.x, c.y);
  QCOMPARE(OffThreadSeriesItem::drawnSeries(c.chart), (QList<QAbstractSeries*>{drawn, second}));
  QCOMPARE(OffThreadSeriesItem::listedSeries(c.chart),
           (QList<QAbstractSeries*>{drawn, second, own}));
  QChart other;
  QVERIFY(OffThreadSeriesItem::drawnSeries(&other).isEmpty());
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::OffThreadTest)
#include "off_thread_test.moc"
