// A keyboard drawn in the dock: the notes of the current mapping in the colours of the
// MIDIKey colour map, low to high (paper Fig. 6a as a widget). Clicking a key emits keyClicked.
#ifndef pqPianoKeyboardWidget_h
#define pqPianoKeyboardWidget_h

#include <QColor>
#include <QVector>
#include <QWidget>

class pqPianoKeyboardWidget : public QWidget
{
  Q_OBJECT
public:
  explicit pqPianoKeyboardWidget(QWidget* parent = nullptr);

  struct Key
  {
    int midi;
    QString name;
    QColor color;
  };
  /// The notes to draw, low to high.
  void setKeys(const QVector<Key>& keys);
  const QVector<Key>& keys() const { return this->Keys; }

  /// Highlights one key (e.g. the note playing now); -1 for none.
  void setHighlightedKey(int midi);

  QSize sizeHint() const override { return QSize(360, 72); }
  QSize minimumSizeHint() const override { return QSize(120, 56); }

Q_SIGNALS:
  void keyClicked(int midi);

protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* event) override;

private:
  int keyAt(int x) const;
  QVector<Key> Keys;
  int Highlighted = -1;
};

#endif
