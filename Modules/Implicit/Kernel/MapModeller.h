// The one way from a map document to its geologic model: interpreted
// (MapInterpreter.h) and modelled (GeologicModeller.h). A MapModeller keeps
// what it made, so that modelling the document again after a change redoes
// only what the change touches: the contacts graph from the first stroke
// that changed, the series and faults whose inputs changed. modelMap keeps
// nothing. Every command, filter and benchmark that turns a document into
// a model goes through here.
#pragma once

#include "GeologicModel.h"
#include "GeologicModeller.h"
#include "MapDocument.h"
#include "MapInterpretation.h"
#include "MapInterpreter.h"

#include <memory>

namespace geosketch
{
/// A document, its interpretation and its model, shared read-only (what a
/// pipeline stage hands downstream).
struct MapModel
{
  std::shared_ptr<const MapDocument> document;
  std::shared_ptr<const MapInterpretation> interpretation;
  std::shared_ptr<const GeologicModel> model;
  std::shared_ptr<const GeologicModelReport> report;
  /// Whether any series was built (else no solid can be made).
  bool anythingBuilt() const;
};

class MapModeller
{
public:
  explicit MapModeller(bool keep = true, const GeologicModelOptions& options = {});

  /// Interprets and models the document.
  MapModel model(MapDocument document);
  /// Models an interpretation made elsewhere (by a MapInterpreter, of this
  /// document).
  MapModel model(std::shared_ptr<const MapDocument> document, std::shared_ptr<const MapInterpretation> interpretation);

  const MapInterpreter::Statistics& lastInterpretation() const { return Interpreter.lastInterpretation(); }
  const GeologicModeller::Statistics& lastBuild() const { return Modeller.lastBuild(); }
  /// Forgets everything kept.
  void clear();

private:
  MapInterpreter Interpreter;
  GeologicModeller Modeller;
  bool Keep = true;
};

/// The document interpreted and modelled, nothing kept.
MapModel modelMap(MapDocument document, const GeologicModelOptions& options = {});
}
