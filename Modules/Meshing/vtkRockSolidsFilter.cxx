#include "vtkRockSolidsFilter.h"

#include "vtkGeologicModelFilter.h"
#include "UpstreamFilter.h"
#include "vtkContactGraphFilter.h"
#include "vtkMapInterpretation.h"
#include "ModelLegend.h"
#include "RockSolidBlocks.h"
#include "PieceRequests.h"
#include "vtkSampledModel.h"
#include "vtkSeriesCSG.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTrivialProducer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkRockSolidsFilter);

vtkRockSolidsFilter::vtkRockSolidsFilter()
{
  this->SetNumberOfInputPorts(1);
  this->Model->SetInputConnection(this->Strokes->GetOutputPort());
  this->Solids->SetInputConnection(this->Model->GetOutputPort());
}

vtkRockSolidsFilter::~vtkRockSolidsFilter() = default;

int vtkRockSolidsFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkRockSolidsFilter::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Piece k of N (several processes): that piece of the grid, sampled and
  // meshed (GridPiece.h).
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkRockSolidsFilter::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole document on every process: the map is small, and the model
  // needs all of it.
  geosketch::askForWholeInput(inputVector[0]->GetInformationObject(0));
  return 1;
}

int vtkRockSolidsFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  this->LastError.clear();
  // The strokes as they are (a shallow copy would drop the interpretation a
  // contacts graph hands down on them).
  // (The producer's MTime includes its output's: a stroke appended to the
  // same polydata reaches the stages inside.)
  if (this->Strokes->GetOutputDataObject(0) != input)
    this->Strokes->SetOutput(input);
  // A contacts graph's output whose interpretation the pipeline did not hand
  // on (ParaView's): the graph's own, put back where it put it.
  if (!vtkMapInterpretation::GetFrom(input) && !input->GetCellData()->GetAbstractArray("Pen"))
    if (auto* contacts = geosketch::upstreamFilter<vtkContactGraphFilter>(this))
      vtkMapInterpretation::SetOn(input, contacts->GetInterpretation());
  this->Model->SetResolution(this->Resolution);
  this->Model->SetCoarseStep(this->CoarseStep);
  this->Solids->SetVolume(this->Volume);
  // The stages' own errors fail this request; their messages say why.
  // The solids' progress is this filter's.
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(this);
  progress->SetCallback([](vtkObject*, unsigned long, void* self, void* amount)
    { static_cast<vtkRockSolidsFilter*>(self)->UpdateProgress(*static_cast<double*>(amount)); });
  const unsigned long observer = this->Solids->AddObserver(vtkCommand::ProgressEvent, progress);
  const auto [piece, pieces] = geosketch::requestedPiece(outputVector->GetInformationObject(0));
  this->Solids->UpdatePiece(piece, pieces, 0);
  this->Solids->RemoveObserver(observer);
  if (*this->Model->GetLastError())
    this->LastError = this->Model->GetLastError();
  else if (*this->Solids->GetLastError())
    this->LastError = this->Solids->GetLastError();
  if (!this->LastError.empty())
  {
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  vtkSampledModel* model = vtkSampledModel::GetFrom(this->Model->GetOutput());
  if (pieces == 1 || !model || !model->Legend)
    output->ShallowCopy(this->Solids->GetOutput());
  else
  {
    // Every process has the same blocks, one per rock of the model in its
    // order (as ParaView merges the pieces' structures): a rock this piece
    // does not reach is an empty block under its name.
    // (With Volume, the rocks' "(volume)" blocks after them alike.)
    vtkMultiBlockDataSet* made = this->Solids->GetOutput();
    const std::vector<geosketch::LegendRock>& legend = *model->Legend;
    const unsigned int rocks = static_cast<unsigned int>(legend.size());
    output->Initialize();
    output->SetNumberOfBlocks(this->Volume ? 2 * rocks : rocks);
    for (unsigned int k = 0; k < output->GetNumberOfBlocks(); ++k)
    {
      const geosketch::LegendRock& rock = legend[k % rocks];
      const bool volume = k >= rocks;
      const std::string name = volume ? rock.name + " (volume)" : rock.name;
      vtkSmartPointer<vtkDataObject> block;
      for (unsigned int b = 0; b < made->GetNumberOfBlocks() && !block; ++b)
        if (made->HasMetaData(b) && name == made->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()))
          block = made->GetBlock(b);
      if (!block)
      {
        // (Its arrays too, with no cells and a volume of 0 here, so that a
        // reader of the pieces finds every rock's colour and name.)
        vtkSmartPointer<vtkDataSet> empty;
        if (volume)
          empty = vtkSmartPointer<vtkUnstructuredGrid>::New();
        else
          empty = vtkSmartPointer<vtkPolyData>::New();
        geosketch::addRockArrays(empty, rock, 0.0);
        block = empty;
      }
      output->SetBlock(k, block);
      output->GetMetaData(k)->Set(vtkCompositeDataSet::NAME(), name.c_str());
    }
  }
  vtkSampledModel::SetOn(output, model);
  return 1;
}

vtkSampledModel* vtkRockSolidsFilter::GetSampledModel()
{
  return vtkSampledModel::GetFrom(this->Model->GetOutput());
}

int vtkRockSolidsFilter::GetNumberOfRocksMeshed()
{
  return this->Solids->GetNumberOfRocksMeshed();
}

int vtkRockSolidsFilter::GetNumberOfRocksKept()
{
  return this->Solids->GetNumberOfRocksKept();
}

int vtkRockSolidsFilter::GetNumberOfSeriesSolved()
{
  return this->Model->GetNumberOfSeriesSolved();
}

void vtkRockSolidsFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution[0] << " x " << this->Resolution[1] << " x " << this->Resolution[2]
     << "\n";
  os << indent << "CoarseStep: " << this->CoarseStep << "\n";
  os << indent << "Volume: " << (this->Volume ? "on" : "off") << "\n";
}
