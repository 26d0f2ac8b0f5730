// The main window's "Sonification" menu. Every action of the dock is a QAction in this menu,
// so it has a place a user can find without the dock, and it is listed (and rebindable) in
// Tools > Customize Shortcuts, which collects the actions of the menu bar.
#ifndef pqSonificationMenu_h
#define pqSonificationMenu_h

class QAction;
class QMenu;

namespace pqSonificationMenu
{
/// The menu (created on first use, before "Help"); nullptr without a main window.
QMenu* menu();
/// Adds `action` to the menu, under the section titled `section` (created on first use), so
/// the dock's panels can each add theirs without knowing about the others.
void addAction(const char* section, QAction* action);
}

#endif
