#include "error_line.h"

namespace apfm::plotter {

namespace {
QString moreCharacters(qsizetype count) {
  return QStringLiteral("… (%1 more characters)").arg(count);
}
}  // namespace

QString errorLine(const QString& text) {
  QString line = text;
  for (QChar& c : line) {
    if (c.category() == QChar::Other_Control || c == QChar::LineSeparator ||
        c == QChar::ParagraphSeparator) {
      c = QLatin1Char(' ');
    }
  }
  if (line.size() <= kMaxErrorLineChars) return line;
  // The suffix for the whole length is the longest any cut can need.
  qsizetype keep = kMaxErrorLineChars - moreCharacters(line.size()).size();
  if (keep > 0 && line.at(keep - 1).isHighSurrogate()) --keep;  // not inside a surrogate pair
  return line.left(keep) + moreCharacters(line.size() - keep);
}

}  // namespace apfm::plotter
