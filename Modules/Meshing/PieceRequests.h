// The pipeline's piece requests as the model's filters answer them
// (several processes: GridPiece.h): each process reads the whole document
// and makes its piece of the grid.
#pragma once

#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <utility>

namespace geosketch
{
/// Asks an input for all of its data (piece 0 of 1, no ghosts), on every process.
inline void askForWholeInput(vtkInformation* input)
{
  input->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  input->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  input->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
}

/// The piece an output is asked for: (piece, pieces), (0, 1) when none.
inline std::pair<int, int> requestedPiece(vtkInformation* output)
{
  if (!output->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
    return { 0, 1 };
  const int pieces = std::max(output->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()), 1);
  return { std::clamp(output->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()), 0, pieces - 1), pieces };
}
}
