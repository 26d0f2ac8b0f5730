#include "pqSonificationMenu.h"

#include "pqCoreUtilities.h"

#include <QAction>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>

namespace
{
const char* const MenuName = "menuSonification";
}

QMenu* pqSonificationMenu::menu()
{
  auto* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget());
  if (!window)
  {
    return nullptr;
  }
  QMenuBar* bar = window->menuBar();
  if (auto* existing = bar->findChild<QMenu*>(MenuName))
  {
    return existing;
  }
  auto* menu = new QMenu(QObject::tr("&Sonification"), bar);
  menu->setObjectName(MenuName);
  // Before "Help", where ParaView's own plugin menus go.
  QAction* before = nullptr;
  for (QAction* a : bar->actions())
  {
    if (a->menu() && a->menu()->objectName() == "menu_Help")
    {
      before = a;
    }
  }
  bar->insertMenu(before, menu);
  return menu;
}

void pqSonificationMenu::addAction(const char* section, QAction* action)
{
  QMenu* menu = pqSonificationMenu::menu();
  if (!menu || !action)
  {
    return;
  }
  // A section is a separator titled `section`; its actions follow it up to the next one.
  const QString title = QObject::tr(section);
  QList<QAction*> actions = menu->actions();
  int start = -1;
  for (int i = 0; i < actions.size(); ++i)
  {
    if (actions[i]->isSeparator() && actions[i]->text() == title)
    {
      start = i;
    }
  }
  if (start < 0)
  {
    menu->addSection(title);
    menu->addAction(action);
    return;
  }
  int end = start + 1;
  while (end < actions.size() && !actions[end]->isSeparator())
  {
    ++end;
  }
  menu->insertAction(end < actions.size() ? actions[end] : nullptr, action);
}
