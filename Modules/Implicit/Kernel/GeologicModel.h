// The geologic model of a map (the map-sketch paper, section 7): one HBRBF
// per series through its contacts and orientations, one per fault with its
// displacement field, and the rocks combined by CSG along the series tree.
//
// - A series' function grows toward younger rocks; the base of its rock of
//   age a is the iso-surface f = v_a. Where the legend gives a rock's
//   thickness, v_{a+1} - v_a is that thickness (gradients are unit normals,
//   so f measures distance across the beds); otherwise v_a is solved with
//   the field (all points of a surface share one unknown value), so the
//   thickness comes from the data: on a flat map, outcrop width times the
//   sine of the dip.
// - The order of the v_a is the age order read from the field; it must
//   agree with the interpretation's order, or the series is not built.
// - Faults act youngest first (the last in the document is the youngest). A
//   fault displaces the youngest series its trace crosses on the map and
//   every older series (every series when the map has no contacts); a
//   series is interpolated and evaluated at points restored through the
//   faults that displace it, youngest first, and every older fault is
//   itself restored through the younger ones.
// - CSG: a point belongs to the youngest series (other than the oldest)
//   whose function is at or above its base v_0 at that point; otherwise to
//   the oldest series. Its rock is the one of the highest base below it.
// Series that are unordered or cannot be solved are left out: their volume
// goes to the series below them; a point of an oldest series that cannot be
// built has no rock (Undecided).
#pragma once

#include "FaultDisplacement.h"
#include "Hbrbf.h"
#include "MapConstraints.h"
#include "MapDocument.h"
#include "MapInterpretation.h"

#include <cstdint>
#include <string>
#include <vector>

namespace geosketch
{
struct SeriesModelReport
{
  int series = 0; // index into MapInterpretation::series
  std::vector<std::string> rocks; // oldest first
  bool built = false;
  std::string message;             // why it was not built
  std::vector<double> surfaceValues; // v_a per rock (NaN for the oldest rock of the oldest series)
  std::vector<bool> surfaceFromData; // false: v_a filled in (no contact of that rock)
  std::size_t contactPoints = 0;
  std::size_t gradients = 0;
  HbrbfReport solve;
  std::vector<int> faults; // structures displacing it, youngest first
};

struct FaultModelReport
{
  int structure = 0;
  bool built = false;
  std::string message;
  double throwValue = 0.0;
  HbrbfReport solve;
};

struct GeologicModelReport
{
  std::vector<SeriesModelReport> series;
  std::vector<FaultModelReport> faults;
  std::vector<std::string> warnings;
  std::vector<std::string> errors;
};

struct GeologicModelOptions
{
  double contactSpacing = 0.0; // 0: 1% of the map diagonal
  /// Merge constraints closer than this fraction of the box's larger side.
  double mergeDistance = 1e-6;
  /// Unknowns above which a series is solved by greedy centre selection
  /// (HbrbfOptions::denseLimit).
  std::size_t denseLimit = HbrbfOptions().denseLimit;
  /// The largest subset greedy selection solves (HbrbfOptions::greedyLimit).
  std::size_t greedyLimit = HbrbfOptions().greedyLimit;
  /// Probes along the box's larger side where a series' field is checked
  /// for turning against its orientations (HbrbfOptions); 0: not checked.
  std::size_t monotoneProbes = 40;
  /// Orientations' gradients lengthened by the local thickness of the rocks
  /// around them, where dense contact points measure it (GradientLengths.h);
  /// false: unit normals.
  bool thicknessGradients = true;
};

/// The model box of a map frame: its bounds from bottom to top.
Box3 modelBox(const MapFrame& map);

class GeologicModel
{
public:
  static constexpr int Outside = -1;   // the point lies outside the model box
  static constexpr int Undecided = -2; // the point lies in a series that could not be built

  GeologicModel() = default;

  /// Builds the model (GeologicModeller, with nothing kept). Never throws
  /// for bad geology: a series or fault that cannot be built is reported
  /// (with its reason) and left out.
  static GeologicModel build(const MapDocument& document, const MapInterpretation& interpretation,
    GeologicModelReport* report = nullptr, const GeologicModelOptions& options = {});

  const Box3& box() const { return Box; }
  /// All rocks of the model: series in the interpretation's order, each oldest first.
  const std::vector<std::string>& rockNames() const { return RockNames; }
  int rockIndex(const std::string& name) const;
  /// The series (index into the interpretation) of each rock.
  int seriesOfRock(int rock) const { return RockSeries.at(static_cast<std::size_t>(rock)); }
  /// The age of a rock in its series (0 = oldest).
  int ageOfRock(int rock) const { return RockAge.at(static_cast<std::size_t>(rock)); }
  /// Series indices from oldest to youngest.
  const std::vector<int>& seriesByAge() const { return Order; }

  /// The rock index at x, Outside or Undecided.
  int rockAt(const Point3& x) const;
  /// rockAt for points[0..count). Reentrant: callers may split ranges across threads.
  void classify(const Point3* points, std::size_t count, int* rocks) const;

  /// Whether series s was built, its function at x (in present-day
  /// coordinates: restored through its faults) and the base value of its rock `age`.
  bool seriesBuilt(int s) const;
  double seriesValue(int s, const Point3& x) const;
  /// The gradient of the series' function at the restored point (its
  /// direction is stratigraphic up: toward younger beds).
  Eigen::Vector3d seriesGradient(int s, const Point3& x) const;
  double surfaceValue(int s, int age) const;
  /// x carried back through the faults that displace series s.
  Point3 restoreForSeries(int s, const Point3& x) const;

  /// The faults that were built, youngest first, and the structure index of each.
  const std::vector<FaultDisplacement>& faults() const { return Faults; }

  ///@{
  /// Fault blocks, for meshing each block with sharp fault faces. A block is
  /// a bit mask over faults() (bit f set: the hanging wall of fault f), the
  /// side of each fault taken at the point restored through the younger
  /// ones. `blockOf` gives the block of x; the *InBlock functions evaluate
  /// as if x lay in block `mask`, continuing each block's geometry across
  /// its faults (so they are smooth where the real functions jump).
  std::uint64_t blockOf(const Point3& x) const;
  double seriesValueInBlock(int s, const Point3& x, std::uint64_t mask) const;
  Eigen::Vector3d seriesGradientInBlock(int s, const Point3& x, std::uint64_t mask) const;
  /// Fault f's function (index into faults()) at x restored through the
  /// younger faults as block `mask` says.
  double faultValueInBlock(int f, const Point3& x, std::uint64_t mask) const;
  Eigen::Vector3d faultGradientInBlock(int f, const Point3& x, std::uint64_t mask) const;
  /// The value, and the gradient when `gradient` is not null, in one pass
  /// (what meshing samples).
  double seriesInBlock(int s, const Point3& x, std::uint64_t mask, Eigen::Vector3d* gradient) const;
  double faultInBlock(int f, const Point3& x, std::uint64_t mask, Eigen::Vector3d* gradient) const;
  /// Every fault's function at x as in block `mask`, into values[0..faults().size()):
  /// faultInBlock(f, x, mask, nullptr) for each f, bit for bit, but the
  /// restoration through the younger faults made once (fault f's value and
  /// its gradient for the restoration in one pass).
  void faultsInBlock(const Point3& x, std::uint64_t mask, double* values) const;
  ///@}
  /// Whether series s has no parent (its oldest rock has no base).
  bool seriesIsOldest(int s) const { return Series.at(static_cast<std::size_t>(s)).root; }
  std::size_t numberOfSeries() const { return Series.size(); }
  /// The faults that displace series s, as a mask over faults() (its
  /// function in two blocks is the same where they agree on these).
  std::uint64_t faultsDisplacingSeries(int s) const;
  const std::vector<int>& faultStructures() const { return FaultStructure; }

  ///@{
  /// The identity of a series' function (with its rocks' base values) and
  /// of a fault's (with its displacement): two models built by one
  /// GeologicModeller whose series (or faults) have the same id have the
  /// same function, so that what was made from it can be kept. 0: not built.
  std::uint64_t seriesFunctionId(int s) const { return Series.at(static_cast<std::size_t>(s)).id; }
  std::uint64_t faultFunctionId(int f) const { return FaultIds.at(static_cast<std::size_t>(f)); }
  ///@}
  /// The function of the fault given by its structure index (> 0 on the
  /// hanging wall), at x restored through the younger faults; NaN when that
  /// fault was not built.
  double faultValue(int structure, const Point3& x) const;
  Eigen::Vector3d faultGradient(int structure, const Point3& x) const;

private:
  friend class GeologicModeller;
  struct SeriesField
  {
    std::uint64_t id = 0;
    bool built = false;
    bool root = false;
    Hbrbf field;
    std::vector<double> base; // v_a; -inf for the oldest rock of the oldest series
    std::vector<int> rocks;   // global rock indices, oldest first
    std::vector<int> faults;  // indices into Faults, youngest first
  };
  int rockInSeries(const SeriesField& s, double f) const;

  Box3 Box;
  std::vector<std::string> RockNames;
  std::vector<int> RockSeries;
  std::vector<int> RockAge;
  std::vector<int> Order; // oldest first
  std::vector<SeriesField> Series;
  std::vector<FaultDisplacement> Faults; // youngest first
  std::vector<int> FaultStructure;       // the structure index of each
  std::vector<std::uint64_t> FaultIds;   // the identity of each
};

/// A fault's offset inferred from the data on both sides of it, as GemPy
/// does: the series are solved with a fault-block drift (the hanging-wall
/// indicator times the taper) instead of a displacement, and the jump c of
/// the field across the fault is turned into a throw by the field's rate of
/// change along the fault's restoration vector: throw = c / (grad f . r).
/// Positive: the fault moves as its type says; negative: the other way.
struct ThrowEstimate
{
  int structure = 0;
  bool estimated = false;     // false: no series has data on both sides
  double signedThrow = 0.0;
  std::size_t hangingWallPoints = 0;
  std::size_t footwallPoints = 0;
};

std::vector<ThrowEstimate> inferFaultThrows(const MapDocument& document,
  const MapInterpretation& interpretation, const GeologicModelOptions& options = {});

/// How well the model honours the contact observations: a point labelled R
/// is honoured when the rock just above it (`step` map units along R's
/// series gradient: stratigraphically above, which is vertically above
/// except on overturned limbs) is R and the rock just below is the next
/// older rock of R's series (for the oldest rock of a series, any rock of an
/// older series).
struct ContactHonour
{
  std::size_t observations = 0; // inside the model box
  std::size_t honoured = 0;
  std::size_t outside = 0; // observations outside the model box (not counted)
  double share() const { return observations ? double(honoured) / double(observations) : 1.0; }
};

ContactHonour honouredContacts(const GeologicModel& model, const MapDocument& document, double step);
}
