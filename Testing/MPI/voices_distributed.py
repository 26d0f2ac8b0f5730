"""NumberOfVoices > 1 under MPI is a clear error on every rank (the gather carries the field
voice only), not a hang or a crash: the audio is the field voice's, equal to one voice's.

    mpiexec -np 2 pvbatch --mpi --symmetric voices_distributed.py PLUGIN
"""
import sys

from paraview.simple import LoadPlugin, Wavelet
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkParallelCore import vtkMultiProcessController

LoadPlugin(sys.argv[1], remote=False, ns=globals())
rank = vtkMultiProcessController.GetGlobalController().GetLocalProcessId()
ranks = vtkMultiProcessController.GetGlobalController().GetNumberOfProcesses()
assert ranks == 2, "run with 2 ranks, got %d" % ranks

wavelet = Wavelet(WholeExtent=[-10, 10, -10, 10, -10, 10])
ray = RaySonification(Input=wavelet, Scalars=["POINTS", "RTData"],  # noqa: F821 (LoadPlugin)
                      Point1=[-10, -2, 1], Point2=[10, 3, -1])
errors = []
algorithm = ray.GetClientSideObject()
algorithm.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: errors.append(event))
# vtkErrorMacro's text goes to the output window; the event says that one was raised here.
ray.NumberOfVoices = 2
ray.UpdatePipeline()
assert errors, "rank %d: NumberOfVoices 2 under MPI raised no error" % rank


def voices_of_modes():
    table = algorithm.GetOutputDataObject(2)
    column = table.GetColumnByName("Voice")
    return [column.GetValue(i) for i in range(table.GetNumberOfRows())]


def mono():
    column = algorithm.GetOutputDataObject(0).GetColumnByName("Mono")
    return [column.GetValue(i) for i in range(column.GetNumberOfTuples())]


if rank == 0:
    two = voices_of_modes()
    assert two and set(two) == {1}, "rank 0: the field voice alone, got voices %s" % set(two)
    audio_two = mono()
errors.clear()
ray.NumberOfVoices = 1
ray.UpdatePipeline()
assert not errors, "rank %d: one voice under MPI raised an error" % rank
if rank == 0:
    assert voices_of_modes() == two, "one voice: the same modes"
    assert mono() == audio_two, "one voice: the same audio, sample for sample"
print("rank %d: ok" % rank)
