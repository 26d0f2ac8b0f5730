#ifndef pqSonicHelpRegistration_h
#define pqSonicHelpRegistration_h

#include <QObject>

class QTemporaryFile;

/**
 * Registers SonicVolume's help (the user's guide and the proxies' pages, one Qt help file
 * with the namespace SonicVolume.org) with ParaView's help engine where ParaView does not do it
 * itself.
 *
 * With Qt 5, paraview_add_plugin embeds the help file in the plugin and ParaView's
 * pqPluginDocumentationBehavior registers it (DOCUMENTATION_DIR in Plugin/CMakeLists.txt);
 * this class then finds no resource and does nothing. ParaView 5.13 built with Qt 6 skips that
 * step ("Building the plugin documentation with Qt6 is not supported": its proxy pages need Qt
 * 5's xmlpatterns), so Plugin/CMakeLists.txt builds the same help file with ParaView's own
 * functions and compiles it in as the Qt resource :/SonicVolumeHelp/SonicVolume.qch, which
 * this class writes to a temporary file and registers. Either way Help and each filter's "?"
 * open the same pages (GUI.HelpShowsPluginPages checks it in the client).
 */
class pqSonicHelpRegistration : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  explicit pqSonicHelpRegistration(QObject* parent = nullptr);
  ~pqSonicHelpRegistration() override;

  // Called by the auto-start interface when the plugin loads and when ParaView exits.
  void startup();
  void shutdown();

  /// The help namespace of the plugin's pages (paraview_client_generate_help's default).
  static const char* helpNamespace();

private:
  QTemporaryFile* File = nullptr;
};

#endif
