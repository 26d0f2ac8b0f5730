#ifndef pqSonicFileChooserPropertyWidget_h
#define pqSonicFileChooserPropertyWidget_h

#include <pqPropertyWidget.h>

/**
 * The file chooser of a filter's file-name property that is not the file the filter reads
 * (Ray Sonification's HRTF File, Note Pattern Query's Pattern File), for
 * panel_widget="sonicvolume_file_chooser" in the XML.
 *
 * ParaView draws its own file chooser only for a property with a FileListDomain, and takes the
 * first such property for the file a reader reads: the Information tab then lists the HRTF as
 * "File Properties: default.sofa". This widget gives the same chooser (one file, the
 * <FileChooser extensions=... file_description=...> hints as filters, the session's file
 * dialog) to a property without that domain.
 */
class pqSonicFileChooserPropertyWidget : public pqPropertyWidget
{
  Q_OBJECT
  typedef pqPropertyWidget Superclass;

public:
  pqSonicFileChooserPropertyWidget(
    vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent = nullptr);
  ~pqSonicFileChooserPropertyWidget() override = default;
};

#endif
