// The window of `geosketch view` (command-line.md): the block model as a
// live scene (vtkCutBlockScene) with a cut-plane widget
// (vtkImplicitPlaneWidget2), a slider for the exploded view's gap, one for
// the vertical exaggeration, and key `c` turning the cut on and off. Made
// once, then left to a person (run), or driven by recorded interaction
// events (play, vtkInteractorEventRecorder's format) and photographed
// (writePng, state), so that a session can be replayed and tested.
#pragma once

#include <memory>
#include <string>

class vtkMultiBlockDataSet;

namespace geosketch::cli
{
class ViewWindow
{
public:
  /// The window's size in pixels; recorded event positions are pixels of it.
  static constexpr int Width = 1200;
  static constexpr int Height = 900;

  /// The rocks (each in the colour its block carries) at vertical
  /// exaggeration `zscale`, cut by the vertical plane through the middle
  /// with the southern half removed. Opens the window (needs an X display).
  ViewWindow(vtkMultiBlockDataSet* solids, double zscale, const std::string& title);
  ~ViewWindow();
  ViewWindow(const ViewWindow&) = delete;
  ViewWindow& operator=(const ViewWindow&) = delete;

  /// Writes the interaction events of the session that follows (run) to
  /// `path`, through a temporary name renamed when the window closes. Keys e
  /// and q end the recording (and the session).
  void record(const std::string& path);

  /// Plays the events of `path` (checkEventFile first) into the window as if
  /// a person made them: the widgets, sliders, keys and camera respond.
  void play(const std::string& path);

  /// Leaves the window to the person until it is closed (or q is pressed).
  void run();

  /// The window's picture (written to a temporary name, renamed).
  void writePng(const std::string& path);

  /// What the window shows, as one line of JSON: the cut (`enabled`, a point
  /// `origin` of the plane and its `normal` toward the removed part, in the
  /// coordinates of the scene as shown), `gap`, `zscale`, the `camera`
  /// (`position`, `focal_point`, `view_up`, `view_angle` in degrees) and the
  /// window `size`.
  std::string state() const;

private:
  struct Parts;
  std::unique_ptr<Parts> parts;
};

/// Checks that `path` can be read and holds interaction events as
/// vtkInteractorEventRecorder writes them (`EventName X Y ...` per line, `#`
/// comments); a DocumentError naming the file and the line otherwise.
void checkEventFile(const std::string& path);
}
