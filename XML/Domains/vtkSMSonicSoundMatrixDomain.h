/**
 * @class vtkSMSonicSoundMatrixDomain
 * @brief Input domain of Sound Matrix Chords: a sound matrix.
 *
 * ParaView's InputArrayDomain can ask for a one-component point array but not for one by
 * name, so on its own it offered Sound Matrix Chords on any image with a scalar array (a plain
 * Wavelet), where the filter can only fail. This domain accepts what the filter consumes, the
 * Sound Matrix output (port 3) of Ray Sonification or anything shaped like it: image data, flat
 * along z (columns along x, one row per ray along y), with the one-component point array
 * MIDIKey. It reads the input's data information, so an input that has not run yet is not in
 * the domain (the Filters menu is refreshed when it has).
 *
 * XML, inside the InputProperty: <SonicSoundMatrixDomain name="sound_matrix"/>
 */
#ifndef vtkSMSonicSoundMatrixDomain_h
#define vtkSMSonicSoundMatrixDomain_h

#include "SonicVolumeDomainsModule.h" // for export macro
#include "vtkSMDomain.h"

class vtkPVDataInformation;

class SONICVOLUMEDOMAINS_EXPORT vtkSMSonicSoundMatrixDomain : public vtkSMDomain
{
public:
  static vtkSMSonicSoundMatrixDomain* New();
  vtkTypeMacro(vtkSMSonicSoundMatrixDomain, vtkSMDomain);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// IN_DOMAIN when every (unchecked) input of the property is a sound matrix.
  int IsInDomain(vtkSMProperty* property) override;

  /// Whether data of this description is a sound matrix: image data, one point thick along z,
  /// with a one-component point array MIDIKey.
  static bool IsSoundMatrix(vtkPVDataInformation* info);

protected:
  vtkSMSonicSoundMatrixDomain() = default;
  ~vtkSMSonicSoundMatrixDomain() override = default;

private:
  vtkSMSonicSoundMatrixDomain(const vtkSMSonicSoundMatrixDomain&) = delete;
  void operator=(const vtkSMSonicSoundMatrixDomain&) = delete;
};

#endif
