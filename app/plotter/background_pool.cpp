#include "background_pool.h"

#include <QThread>
#include <QThreadPool>
#include <algorithm>

namespace apfm::plotter {

QThreadPool* backgroundPool() {
  // Never destroyed before the jobs' watchers: it lives to the end of the process, and Qt waits
  // for its threads there.
  static QThreadPool* const pool = [] {
    auto* p = new QThreadPool;
    p->setObjectName(QStringLiteral("apfm-background"));
    p->setMaxThreadCount(std::max(2, QThread::idealThreadCount()));
    return p;
  }();
  return pool;
}

}  // namespace apfm::plotter
