// Small adjustments that let the Sonification dock's panels live in a narrow scroll area.
#ifndef pqSonificationPanelWidgets_h
#define pqSonificationPanelWidgets_h

class QWidget;

namespace pqSonificationPanelWidgets
{
/// Lists, combo boxes and spin boxes inside the dock's scroll area would take the mouse wheel
/// while the user scrolls the dock past them. `widget` (and, for a list, its viewport and
/// scroll bars) then takes the wheel only once it has keyboard focus (a click, or Tab); until
/// then the wheel scrolls the dock, as in ParaView's Properties panel.
void guardWheel(QWidget* widget);

/// The style gives every push button of `panel` at least 80 px, so three in a row overflow a
/// 320 px dock. Each may shrink to its text plus a small margin instead (never cut).
void compactButtons(QWidget* panel);
}

#endif
