// The "Live sound" section of the Sonification dock: sound while a ray is dragged
// (pqSonificationScrub: on/off, a sweep or a chord, its length) and listening at the pointer
// (pqSonificationPointer: on/off, the note found under the pointer). The check boxes mirror
// the two QActions of the Sonification menu (Ctrl+Shift+D, Ctrl+Shift+H); the layout is
// pqLiveSoundPanel.ui.
#ifndef pqLiveSoundPanel_h
#define pqLiveSoundPanel_h

#include <QGroupBox>

#include <memory>

class pqSonificationPointer;
class pqSonificationScrub;

namespace Ui
{
class pqLiveSoundPanel;
}

class pqLiveSoundPanel : public QGroupBox
{
  Q_OBJECT
public:
  pqLiveSoundPanel(pqSonificationScrub* scrub, pqSonificationPointer* pointer, QWidget* parent = nullptr);
  ~pqLiveSoundPanel() override;

Q_SIGNALS:
  void status(const QString& text);

private:
  std::unique_ptr<Ui::pqLiveSoundPanel> Ui;
};

#endif
