#pragma once

class QTextStream;

namespace apfm::plotter {

class PlotterCommandLine;

/// `apfm-plotter --connect URL [--record OUT] --for S`: connects (RobotConnection), records every
/// frame for S seconds (reconnecting as the window does), writes OUT atomically and prints one
/// line of JSON, {"frames", "dropped", "refused", "reconnects", "out"}; returns 0. When the first
/// connection fails (no server, not a Foxglove WebSocket server, both subprotocols refused, no
/// LaserScan channel within 5 s) or no scan came at all, prints one line naming the URL on `err`,
/// writes nothing and returns 2. SIGTERM or SIGINT end the recording early, as the end of S does.
int runRobotRecordCommand(const PlotterCommandLine& command_line, QTextStream& out,
                          QTextStream& err);

}  // namespace apfm::plotter
