// The nearest filter of a class upstream of an algorithm's first input,
// through any filters in between: where a pipeline does not hand a data
// object's information on (ParaView's does not), what a stage carries on
// its output (an interpretation, a model) is asked of the stage itself.
#pragma once

#include "vtkAlgorithm.h"

namespace geosketch
{
template <class Filter>
Filter* upstreamFilter(vtkAlgorithm* algorithm)
{
  vtkAlgorithm* up = algorithm && algorithm->GetNumberOfInputPorts() && algorithm->GetNumberOfInputConnections(0)
    ? algorithm->GetInputAlgorithm(0, 0) : nullptr;
  for (int hops = 0; up && hops < 1000; ++hops)
  {
    if (auto* found = Filter::SafeDownCast(up))
      return found;
    up = up->GetNumberOfInputPorts() && up->GetNumberOfInputConnections(0) ? up->GetInputAlgorithm(0, 0) : nullptr;
  }
  return nullptr;
}
}
