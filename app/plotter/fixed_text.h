#pragma once

#include <QString>

namespace apfm::plotter {

/// `value` in fixed point with `decimals` decimals, without the minus sign of a value that rounds
/// to zero: a safe direction of -0.01° reads "0.0°", not "-0.0°".
inline QString fixedText(double value, int decimals) {
  QString text = QString::number(value, 'f', decimals);
  if (text.startsWith(QLatin1Char('-')) && text.mid(1) == QString::number(0.0, 'f', decimals)) {
    text.remove(0, 1);
  }
  return text;
}

}  // namespace apfm::plotter
