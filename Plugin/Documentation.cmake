# The plugin's help in ParaView: the user's guide (Plugin/Documentation/*.md, Markdown, which
# GitHub shows and ParaView's help browser, a QTextBrowser, renders from the .md suffix) and
# the proxies' own pages generated from the XML, as one Qt help file with the namespace
# SonicVolume.org and the table of contents Plugin/Documentation/toc.xml. Help shows it in
# its contents, and each filter's "?" opens its page.
#
# The guide is staged in the build folder: its pictures from Data/ (the demos' figures, which
# the guide links as ../../Data/x.png so that they show on GitHub) are copied into images/ and
# their links rewritten to images/x.png; links to other files of the source tree and to the
# videos (which a help browser can neither reach nor play) become their path as text. Included by Plugin/CMakeLists.txt, which
# passes _sonic_doc_plugin_args to paraview_add_plugin.
#
# Sets: _sonic_doc_plugin_args (arguments of paraview_add_plugin), _sonic_doc_resources (a
# .qrc for Qt 6 builds) and SONICVOLUME_HELP_QCH (the help file, for Help.Contents).
set(_sonic_doc_src "${CMAKE_CURRENT_SOURCE_DIR}/Documentation")
set(_sonic_doc_stage "${CMAKE_CURRENT_BINARY_DIR}/Documentation")
set(_sonic_doc_plugin_args)
set(_sonic_doc_resources)
set(SONICVOLUME_HELP_QCH "")
if (NOT SONICVOLUME_BUILD_GUI)
  set(_sonic_doc_plugin_args XML_DOCUMENTATION OFF)
  return ()
endif ()

file(REMOVE_RECURSE "${_sonic_doc_stage}")
file(GLOB _sonic_doc_pages CONFIGURE_DEPENDS "${_sonic_doc_src}/*.md")
file(GLOB _sonic_doc_images CONFIGURE_DEPENDS "${_sonic_doc_src}/images/*.png")
file(GLOB _sonic_doc_videos CONFIGURE_DEPENDS "${_sonic_doc_src}/videos/*")
set(_sonic_doc_staged)
foreach (page IN LISTS _sonic_doc_pages)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${page}")
  file(READ "${page}" text)
  string(REGEX MATCHALL "\\.\\./\\.\\./Data/[A-Za-z0-9_.-]+\\.png" data_images "${text}")
  foreach (image IN LISTS data_images)
    get_filename_component(name "${image}" NAME)
    configure_file("${_sonic_doc_src}/${image}" "${_sonic_doc_stage}/images/${name}" COPYONLY)
    list(APPEND _sonic_doc_staged "${_sonic_doc_src}/${image}")
  endforeach ()
  string(REGEX REPLACE "\\.\\./\\.\\./Data/([A-Za-z0-9_.-]+\\.png)" "images/\\1" text "${text}")
  # Links to other files of the source tree ([text](../../Data/x.wav), the benchmarks' README)
  # and to the videos, which a help browser can neither reach nor play: named as text.
  string(REGEX REPLACE "\\[([^]]*)\\]\\(\\.\\./\\.\\./([^)#]+)(#[^)]*)?\\)"
    "\\1 (`\\2` in the source tree)" text "${text}")
  string(REGEX REPLACE "\\[([^]]*)\\]\\((videos/[A-Za-z0-9_.-]+\\.(mp4|webm))\\)"
    "\\1 (`Plugin/Documentation/\\2` in the source tree)" text "${text}")
  get_filename_component(name "${page}" NAME)
  file(WRITE "${_sonic_doc_stage}/${name}" "${text}")
endforeach ()
# index.html: the home page ParaView's help opens when these are the first pages it has.
file(GLOB _sonic_doc_html CONFIGURE_DEPENDS "${_sonic_doc_src}/*.html")
foreach (html IN LISTS _sonic_doc_html)
  get_filename_component(name "${html}" NAME)
  configure_file("${html}" "${_sonic_doc_stage}/${name}" COPYONLY)
endforeach ()
foreach (image IN LISTS _sonic_doc_images)
  get_filename_component(name "${image}" NAME)
  configure_file("${image}" "${_sonic_doc_stage}/images/${name}" COPYONLY)
endforeach ()
file(READ "${_sonic_doc_src}/toc.xml" _sonic_doc_toc)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_sonic_doc_src}/toc.xml")
# Every staged file is a dependency of the help file, so an edited page or picture rebuilds it.
set(_sonic_doc_depends ${_sonic_doc_pages} ${_sonic_doc_html} ${_sonic_doc_images} ${_sonic_doc_staged}
  "${_sonic_doc_src}/toc.xml")
set(_sonic_doc_patterns "*.md" "images/*.png")

if (SONICVOLUME_QT_MAJOR_VERSION EQUAL 5)
  set(_sonic_doc_plugin_args
    XML_DOCUMENTATION ON
    DOCUMENTATION_DIR "${_sonic_doc_stage}"
    DOCUMENTATION_TOC "${_sonic_doc_toc}"
    DOCUMENTATION_ADD_PATTERNS ${_sonic_doc_patterns}
    DOCUMENTATION_DEPENDENCIES ${_sonic_doc_depends})
  set(SONICVOLUME_HELP_QCH "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/SonicVolume.qch")
else ()
  # Qt 6 (ParaView 5.13): paraview_add_plugin skips the help; the same two steps with
  # ParaView's functions, the result compiled in as a Qt resource (pqSonicHelpRegistration).
  set(_sonic_doc_plugin_args XML_DOCUMENTATION OFF)
  set(_sonic_help_dir "${CMAKE_CURRENT_BINARY_DIR}/paraview_help")
  paraview_client_documentation(
    TARGET SonicVolume_doc
    OUTPUT_DIR "${_sonic_help_dir}"
    XMLS ${_sonic_doc_xmls})
  paraview_client_generate_help(
    NAME SonicVolume
    OUTPUT_PATH _sonic_help_qch
    OUTPUT_DIR "${_sonic_help_dir}"
    TARGET SonicVolume_qch
    SOURCE_DIR "${_sonic_doc_stage}"
    TABLE_OF_CONTENTS "${_sonic_doc_toc}"
    DEPENDS SonicVolume_doc ${_sonic_doc_depends}
    PATTERNS "*.html" "*.css" "*.png" ${_sonic_doc_patterns}
    RESOURCE_FILE "${CMAKE_CURRENT_BINARY_DIR}/SonicVolumeHelp.qrc"
    RESOURCE_PREFIX "SonicVolumeHelp")  # the function adds the leading "/"
  set(_sonic_doc_resources "${CMAKE_CURRENT_BINARY_DIR}/SonicVolumeHelp.qrc")
  set(SONICVOLUME_HELP_QCH "${_sonic_help_qch}")
endif ()
set(SONICVOLUME_HELP_QCH "${SONICVOLUME_HELP_QCH}" CACHE INTERNAL "the plugin's Qt help file")
