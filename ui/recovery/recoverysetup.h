#pragma once
// Wires autosave and the start-up recovery prompt into a designer window.
// Environment (for tests and scripted runs):
//   FD_RECOVERY_DIR=DIR   recovery files go to DIR instead of AutoSaver::defaultDirectory()
//   FD_NO_RECOVERY=1      no start-up prompt (autosave still runs)
// The prompt can also be turned off with the setting "recovery/prompt" = false.

class QString;

namespace fd {

class AutoSaver;
class MainWindow;

/// The recovery directory: FD_RECOVERY_DIR or AutoSaver::defaultDirectory().
QString recoveryDirectory();
/// Creates the window's AutoSaver (a child of the window, status messages in
/// its status bar, removed cleanly when the application quits normally) and,
/// unless disabled (or `prompt` is false: a second window), schedules the recovery prompt once the
/// event loop runs.
AutoSaver* installRecovery(MainWindow* window, bool prompt = true);

}  // namespace fd
