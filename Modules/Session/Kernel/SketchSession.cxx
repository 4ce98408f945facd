#include "SketchSession.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>
#include <utility>

namespace geosketch
{
std::size_t workingMemoryPerThread(const SketchSessionOptions& options)
{
  constexpr std::size_t MiB = std::size_t(1) << 20;
  if (!options.solids)
    return 16 * MiB;
  const auto& r = *options.solids;
  const double nodes = std::max(0.0, double(r[0])) * std::max(0.0, double(r[1])) * std::max(0.0, double(r[2]));
  return static_cast<std::size_t>(std::clamp(200.0 * nodes, 16.0 * MiB, 256.0 * MiB));
}

SketchSession::SketchSession(MapDocument document, SketchSessionOptions options)
  : Options(std::move(options))
  , Modeller(true, Options.model)
{
  if (Options.solids)
    for (int n : *Options.solids)
      if (n < 2)
        throw std::invalid_argument("sketch session: the solids' resolution needs at least 2 points along each axis");
  rebuild(std::move(document), nullptr);
}

void SketchSession::setSolidsResolution(std::optional<std::array<int, 3>> resolution)
{
  if (resolution)
    for (int n : *resolution)
      if (n < 2)
        throw std::invalid_argument("sketch session: the solids' resolution needs at least 2 points along each axis");
  const std::optional<std::array<int, 3>> was = Options.solids;
  Options.solids = resolution;
  try
  {
    rebuild(document(), nullptr);
  }
  catch (...)
  {
    Options.solids = was; // (the solids as they were)
    throw;
  }
}

void SketchSession::rebuild(MapDocument document, SketchChange* change)
{
  const auto start = std::chrono::steady_clock::now();
  std::set<std::uint64_t> seriesBefore, faultsBefore;
  if (Current.model)
  {
    for (std::size_t s = 0; s < Current.model->numberOfSeries(); ++s)
      seriesBefore.insert(Current.model->seriesFunctionId(static_cast<int>(s)));
    for (std::size_t f = 0; f < Current.model->faults().size(); ++f)
      faultsBefore.insert(Current.model->faultFunctionId(static_cast<int>(f)));
  }
  std::set<std::string> rocksBefore;
  for (const auto& s : Solids)
    rocksBefore.insert(Current.model->rockNames()[static_cast<std::size_t>(s->rock)]);

  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::time_point from, Clock::time_point to)
  { return std::chrono::duration<double, std::milli>(to - from).count(); };
  // (Made aside and taken only once all is made: a stage that throws, a
  // grid too large for the memory say, leaves the session as it was. The
  // stages' kept work is only ever reused for equal inputs.)
  auto doc = std::make_shared<const MapDocument>(std::move(document));
  auto interpretation = std::make_shared<const MapInterpretation>(Interpreter.interpret(*doc));
  const auto interpreted = Clock::now();
  MapModel next = Modeller.model(std::move(doc), std::move(interpretation));
  const auto modelled = Clock::now();
  auto sampled = modelled;
  const GeologicModel& model = *next.model;
  RockSolidsReport meshed;
  std::shared_ptr<const ModelSamples> samples;
  SharedRockSolids solids;
  if (Options.solids)
  {
    const auto& r = *Options.solids;
    samples = Sampler.sample(model, r[0], r[1], r[2], Options.coarseStep, Options.parallel);
    sampled = Clock::now();
    solids = Mesher.mesh(model, *samples, RockSolidsOptions(), Options.parallel, &meshed);
  }
  else
  {
    Sampler.clear();
    Mesher.clear();
  }
  Current = std::move(next);
  Samples = std::move(samples);
  Solids = std::move(solids);
  if (!change)
    return;
  for (std::size_t s = 0; s < model.numberOfSeries(); ++s)
  {
    const std::uint64_t id = model.seriesFunctionId(static_cast<int>(s));
    const int seriesId = Current.interpretation->series[s].id;
    if (id == 0)
      continue; // not built
    (seriesBefore.count(id) ? change->seriesKept : change->seriesSolved).push_back(seriesId);
  }
  for (std::size_t f = 0; f < model.faults().size(); ++f)
    if (!faultsBefore.count(model.faultFunctionId(static_cast<int>(f))))
      change->faultsSolved.push_back(model.faultStructures()[f]);
  std::set<int> rebuilt(meshed.meshedRocks.begin(), meshed.meshedRocks.end());
  std::set<std::string> rocksAfter;
  for (const auto& s : Solids)
  {
    const std::string& name = model.rockNames()[static_cast<std::size_t>(s->rock)];
    rocksAfter.insert(name);
    (rebuilt.count(s->rock) ? change->rocksRebuilt : change->rocksKept).push_back(name);
  }
  for (const std::string& name : rocksBefore)
    if (!rocksAfter.count(name))
      change->rocksRemoved.push_back(name);
  change->contactsInserted = Interpreter.lastInterpretation().contactsInserted;
  const auto end = Clock::now();
  change->milliseconds = ms(start, end);
  change->interpretationMs = ms(start, interpreted);
  change->modelMs = ms(interpreted, modelled);
  change->samplingMs = Options.solids ? ms(modelled, sampled) : 0.0;
  change->meshingMs = Options.solids ? ms(sampled, end) : 0.0;
}

void SketchSession::apply(const Edit& e, bool forward, MapDocument& doc) const
{
  using Kind = SketchChange::Kind;
  const auto at = [](auto& list, int index) { return list.begin() + index; };
  // Forward: the edit as made; backward: its inverse.
  switch (e.kind)
  {
    case Kind::AddStroke:
      if (forward)
        doc.strokes.insert(at(doc.strokes, e.index), *e.strokeAfter);
      else
        doc.strokes.erase(at(doc.strokes, e.index));
      break;
    case Kind::RemoveStroke:
      if (forward)
        doc.strokes.erase(at(doc.strokes, e.index));
      else
        doc.strokes.insert(at(doc.strokes, e.index), *e.strokeBefore);
      break;
    case Kind::ReplaceStroke:
      doc.strokes[static_cast<std::size_t>(e.index)] = forward ? *e.strokeAfter : *e.strokeBefore;
      break;
    case Kind::AddStructure:
      if (forward)
        doc.structures.insert(at(doc.structures, e.index), *e.structureAfter);
      else
        doc.structures.erase(at(doc.structures, e.index));
      break;
    case Kind::RemoveStructure:
      if (forward)
        doc.structures.erase(at(doc.structures, e.index));
      else
        doc.structures.insert(at(doc.structures, e.index), *e.structureBefore);
      break;
    case Kind::ReplaceStructure:
      doc.structures[static_cast<std::size_t>(e.index)] = forward ? *e.structureAfter : *e.structureBefore;
      break;
    case Kind::SetColumn:
      doc.column = forward ? e.columnAfter : e.columnBefore;
      break;
    case Kind::SetRock:
      if (forward && !e.rockBefore)
        doc.rocks.insert(at(doc.rocks, e.index), *e.rockAfter);
      else if (forward)
        doc.rocks[static_cast<std::size_t>(e.index)] = *e.rockAfter;
      else if (e.rockBefore)
        doc.rocks[static_cast<std::size_t>(e.index)] = *e.rockBefore;
      else
        doc.rocks.erase(at(doc.rocks, e.index));
      break;
  }
}

SketchChange SketchSession::perform(const Edit& e, bool forward)
{
  SketchChange change;
  change.kind = e.kind;
  change.index = e.index;
  MapDocument doc = document();
  apply(e, forward, doc);
  rebuild(std::move(doc), &change);
  // The stroke that is there now: its outcome.
  const bool strokeThere = (e.kind == SketchChange::Kind::AddStroke && forward) ||
    (e.kind == SketchChange::Kind::RemoveStroke && !forward) || e.kind == SketchChange::Kind::ReplaceStroke;
  if (strokeThere)
  {
    const StrokeOutcome& outcome = interpretation().strokes.at(static_cast<std::size_t>(e.index));
    change.accepted = outcome.accepted;
    change.rule = outcome.rule;
    change.message = outcome.message;
  }
  return change;
}

namespace
{
void checkIndex(int index, std::size_t size, bool inserting, const char* what)
{
  if (index < 0 || static_cast<std::size_t>(index) > size || (!inserting && static_cast<std::size_t>(index) == size))
    throw std::out_of_range(std::string("sketch session: no ") + what + " " + std::to_string(index) + " (there are " +
      std::to_string(size) + ")");
}
}

SketchChange SketchSession::addStroke(Stroke stroke)
{
  return insertStroke(static_cast<int>(document().strokes.size()), std::move(stroke));
}

SketchChange SketchSession::insertStroke(int index, Stroke stroke)
{
  checkIndex(index, document().strokes.size(), true, "stroke");
  Edit e{ SketchChange::Kind::AddStroke, index, std::nullopt, std::move(stroke), std::nullopt, std::nullopt };
  return record(std::move(e));
}

SketchChange SketchSession::removeStroke(int index)
{
  checkIndex(index, document().strokes.size(), false, "stroke");
  Edit e{ SketchChange::Kind::RemoveStroke, index, document().strokes[static_cast<std::size_t>(index)], std::nullopt,
    std::nullopt, std::nullopt };
  return record(std::move(e));
}

SketchChange SketchSession::replaceStroke(int index, Stroke stroke)
{
  checkIndex(index, document().strokes.size(), false, "stroke");
  Edit e{ SketchChange::Kind::ReplaceStroke, index, document().strokes[static_cast<std::size_t>(index)], std::move(stroke),
    std::nullopt, std::nullopt };
  return record(std::move(e));
}

SketchChange SketchSession::addStructure(Structure structure)
{
  Edit e{ SketchChange::Kind::AddStructure, static_cast<int>(document().structures.size()), std::nullopt, std::nullopt,
    std::nullopt, std::move(structure) };
  return record(std::move(e));
}

SketchChange SketchSession::removeStructure(int index)
{
  checkIndex(index, document().structures.size(), false, "structure");
  Edit e{ SketchChange::Kind::RemoveStructure, index, std::nullopt, std::nullopt,
    document().structures[static_cast<std::size_t>(index)], std::nullopt };
  return record(std::move(e));
}

SketchChange SketchSession::replaceStructure(int index, Structure structure)
{
  checkIndex(index, document().structures.size(), false, "structure");
  Edit e{ SketchChange::Kind::ReplaceStructure, index, std::nullopt, std::nullopt,
    document().structures[static_cast<std::size_t>(index)], std::move(structure) };
  return record(std::move(e));
}

SketchChange SketchSession::setColumn(std::vector<ColumnSeries> column)
{
  Edit e{ SketchChange::Kind::SetColumn, 0, std::nullopt, std::nullopt, std::nullopt, std::nullopt };
  e.columnBefore = document().column;
  e.columnAfter = std::move(column);
  SketchChange change = perform(e, true);
  for (const InterpretationError& found : interpretation().errors)
    if (found.rule == "column-disagreement")
    {
      // (Refused: back as it was, nothing recorded; the error copied first,
      // the interpretation it is in goes.)
      const InterpretationError error = found;
      perform(e, false);
      change.accepted = false;
      change.rule = error.rule;
      change.message = error.message;
      return change;
    }
  History.resize(Done);
  History.push_back(std::move(e));
  ++Done;
  return change;
}

SketchChange SketchSession::setRock(RockLegend rock)
{
  const std::vector<RockLegend>& legend = document().rocks;
  int index = static_cast<int>(legend.size());
  for (std::size_t i = 0; i < legend.size(); ++i)
    if (legend[i].name == rock.name)
      index = static_cast<int>(i);
  Edit e{ SketchChange::Kind::SetRock, index, std::nullopt, std::nullopt, std::nullopt, std::nullopt };
  if (index < static_cast<int>(legend.size()))
    e.rockBefore = legend[static_cast<std::size_t>(index)];
  e.rockAfter = std::move(rock);
  return record(std::move(e));
}

SketchChange SketchSession::record(Edit e)
{
  // (Made first: a change that throws is not in the history, and what
  // could be redone stays so.)
  SketchChange change = perform(e, true);
  History.resize(Done);
  History.push_back(std::move(e));
  ++Done;
  return change;
}

SketchChange SketchSession::undo()
{
  if (!canUndo())
    throw std::logic_error("sketch session: nothing to undo");
  SketchChange change = perform(History[Done - 1], false);
  --Done;
  change.undo = true;
  return change;
}

SketchChange SketchSession::redo()
{
  if (!canRedo())
    throw std::logic_error("sketch session: nothing to redo");
  SketchChange change = perform(History[Done], true);
  ++Done;
  change.redo = true;
  return change;
}
}
