#ifndef pqSaveAnimationWithSound_h
#define pqSaveAnimationWithSound_h

#include <QObject>

class QAction;

/**
 * Sonification > Save Animation With Sound...: writes the active render view's animation with
 * the active sonification's audio as one video file (MP4: H.264 + AAC, or WebM), by calling
 * the pvpython helper sonicvolume.save_animation in ParaView's own Python, so the GUI and a
 * script write the same file. With a Ray Sonification or Symmetry Probe active the cursor moves
 * along the ray as it sounds; with a Temporal Sonification the time steps follow its
 * sequence. The action is enabled only when the active source is one of those and ParaView has
 * Python; its tooltip says why it is not.
 *
 * Started by the plugin (paraview_plugin_add_auto_start in Plugin/CMakeLists.txt); its one
 * QAction goes into the Sonification menu (section "Share").
 */
class pqSaveAnimationWithSound : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  explicit pqSaveAnimationWithSound(QObject* parent = nullptr);
  ~pqSaveAnimationWithSound() override = default;

  // Called by the auto-start interface when the plugin loads and when ParaView exits.
  void startup();
  void shutdown();

  /// The Python code that saves `filename` from the active source and view (tested by
  /// GUI.SaveAnimationWithSound through the menu).
  static QByteArray pythonCode(const QString& filename);

private Q_SLOTS:
  void updateEnabled();
  void save();

private:
  QAction* Action = nullptr;
};

#endif
