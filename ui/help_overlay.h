// The keyboard and mouse help overlay (F1 or ?) and the table of gestures it shows.
#pragma once

namespace vs::ui {

struct HelpRow {
    const char* where;
    const char* input;
    const char* action;
};
// Every key and mouse gesture the explorer knows, grouped by where it works (README.md's
// explorer section shows the same gestures, some rows merged: change both).
extern const HelpRow kHelpRows[];
extern const int kHelpRowCount;

// Draws the overlay while `open`; its close button or Esc clears it.
void help_overlay(bool& open);

}  // namespace vs::ui
