// A keyboard drawn in the dock: the notes of the current mapping in the colours of the
// MIDIKey colour map, low to high (paper Fig. 6a as a widget). Clicking a key emits keyClicked;
// the key sounding during playback or mode stepping is lit (setSoundingKey); hovering a key
// shows the range of values the mapping sends to it.
#ifndef pqPianoKeyboardWidget_h
#define pqPianoKeyboardWidget_h

#include <QColor>
#include <QVector>
#include <QWidget>

#include <limits>

class pqPianoKeyboardWidget : public QWidget
{
  Q_OBJECT
  /// The key lit as sounding (-1: none), for the GUI tests.
  Q_PROPERTY(int soundingKey READ soundingKey)
public:
  explicit pqPianoKeyboardWidget(QWidget* parent = nullptr);

  struct Key
  {
    int midi;
    QString name;
    QColor color;
    /// The values mapped to this key, [low, high) (NaN: unknown); see setValueRanges.
    double low = std::numeric_limits<double>::quiet_NaN();
    double high = std::numeric_limits<double>::quiet_NaN();
  };
  /// The notes to draw, low to high.
  void setKeys(const QVector<Key>& keys);
  const QVector<Key>& keys() const { return this->Keys; }
  /// The mapping's degree thresholds (its MIDI_Thresholds: one more than there are keys, the
  /// keys in degree order): key n gets the values [t_n, t_n+1). Any other count clears them.
  void setValueRanges(const QVector<double>& thresholds);

  /// Highlights one key (e.g. the one clicked last); -1 for none.
  void setHighlightedKey(int midi);
  int soundingKey() const { return this->Sounding; }

  QSize sizeHint() const override { return QSize(280, 64); }
  QSize minimumSizeHint() const override { return QSize(112, 48); }

public Q_SLOTS:
  /// Lights the key heard now (playback, mode stepping); -1 for none.
  void setSoundingKey(int midi);

Q_SIGNALS:
  void keyClicked(int midi);

protected:
  bool event(QEvent* event) override;
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* event) override;

private:
  int indexAt(int x) const;
  QVector<Key> Keys;
  int Highlighted = -1;
  int Sounding = -1;
};

#endif
