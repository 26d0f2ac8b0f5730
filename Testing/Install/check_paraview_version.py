"""The ParaView and Qt this build runs with, printed and checked (ctest -R Install.ParaViewVersion -V):
- the ParaView that pvpython runs is the one CMake built the plugin against (the same major,
  minor and patch: a plugin only loads into the ParaView it was built for);
- the plugin links the same Qt major version as ParaView's own Qt libraries (pqCore), so the
  dock never brings a second Qt into the client; a server-only build links no Qt at all.

Usage: pvpython --dr check_paraview_version.py PARAVIEW_VERSION QT_MAJOR PLUGIN.so
       (QT_MAJOR is empty for a build without the dock)
"""
import platform
import re
import subprocess
import sys

built_version, qt_major, plugin = sys.argv[1:4]
from paraview import servermanager  # noqa: E402

manager = servermanager.vtkSMProxyManager
running = "%d.%d.%d" % (manager.GetVersionMajor(), manager.GetVersionMinor(),
                        manager.GetVersionPatch())
failures = []


def linked_qt(path):
    """The major versions of the libQt*Core libraries that `path` loads (ldd)."""
    out = subprocess.run(["ldd", path], stdout=subprocess.PIPE, text=True, check=True).stdout
    return sorted(set(re.findall(r"libQt(\d)Core\.so", out))), out


plugin_qt, plugin_ldd = linked_qt(plugin)
pqcore = re.search(r"(/\S*libpqCore\S*\.so\S*)", plugin_ldd)
paraview_qt = linked_qt(pqcore.group(1))[0] if pqcore else []
print("ParaView %s (built against %s), Python %s, Qt %s (plugin) / %s (ParaView's pqCore)"
      % (running, built_version, platform.python_version(), ",".join(plugin_qt) or "none",
         ",".join(paraview_qt) or "none"))
if running != built_version:
    failures.append("pvpython runs ParaView %s, the plugin was built against %s"
                    % (running, built_version))
if qt_major:
    if plugin_qt != [qt_major]:
        failures.append("the plugin links Qt %s, CMake chose Qt %s" % (plugin_qt, qt_major))
    if paraview_qt != [qt_major]:
        failures.append("ParaView's pqCore links Qt %s, the plugin Qt %s" % (paraview_qt, qt_major))
elif plugin_qt:
    failures.append("a build without the dock links Qt %s" % plugin_qt)
for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)
