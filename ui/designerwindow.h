#pragma once
// The designer's window as the application opens it: a MainWindow with the
// simulation docks (SimDocks), the Design dock and File > Export.
// formation-designer assembles its first window with assembleWindow();
// openInNewWindow() opens another one, so that a derived design (the worst
// start of an estimate) never replaces the document the user is working on.

class QString;

namespace formation {
struct Scenario;
}

namespace fd {

class MainWindow;
class SimDocks;

/// Adds the simulation docks, the Design dock and the export actions to `window`.
SimDocks* assembleWindow(MainWindow* window);

/// A new window like `from` (settings or not, quiet file handling, autosave if `from` has it),
/// offset from it, showing `scenario` as an untitled document named `untitledName`; it is deleted
/// when closed. Returns the shown window.
MainWindow* openInNewWindow(MainWindow* from, const formation::Scenario& scenario, const QString& untitledName);

}  // namespace fd
