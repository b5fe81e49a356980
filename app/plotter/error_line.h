#pragma once

#include <QString>

namespace apfm::plotter {

/// How many characters an error line of the plotter may have, whatever it quotes.
inline constexpr int kMaxErrorLineChars = 300;

/// `text` as one line of at most kMaxErrorLineChars characters: line breaks and other control
/// characters become spaces, and a longer line keeps its start and ends "… (N more
/// characters)". The last guard of every error line the plotter shows (status bar, dialogs,
/// stderr): a 10 kB file name or message must not make a 10 kB line.
QString errorLine(const QString& text);

}  // namespace apfm::plotter
