#pragma once
// File > Export > Video... and Report...: the GUI side of playback/videoexport.h
// and report/reportwriter.h (a file dialog, a progress dialog with Cancel).

namespace fd {

class MainWindow;
class SimDocks;

void installExportActions(MainWindow* window, SimDocks* sim);

}  // namespace fd
