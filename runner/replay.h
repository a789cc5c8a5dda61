#pragma once
// Replay of a recorded trial (`ooe replay TRIAL_DIR --out trial.mp4`): a video, or one frame, of
// what the trial did, made from its folder (trial.json, trajectory.csv, checkpoints/*.map) and its
// scenario, without running the loop again.
//
// A frame at simulated time t (docs/replay.md):
//   left   the scenario's floor plan (top_view.h) with the map of the latest checkpoint at or
//          before t (observed columns, occupied columns in the flight band, labelled voxels), the
//          path flown up to t, each person's ground-truth box (red until found, green from its
//          online found time, trial.json "found") and the vehicle with its heading;
//   right  the camera re-rendered at the vehicle's pose at t (trajectory.csv, linear between
//          rows) by the trial's own camera (sensor_source.h SimulatedRgbdCamera), scaled up by a
//          whole factor when the plan is at least twice as tall;
//   below  a caption: simulated time, people found, the checkpoint shown.
// The camera image is the trial's only where the scenario, the build and the pose are the
// trial's: warnings() says what differs (poses are stored to 0.1 mm and 1e-4 rad, and times
// between trajectory rows are interpolated, so a frame is a re-render, not a recording).

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ooe/runner/top_view.h"

namespace ooe::runner {

struct ReplayConfig {
  double speed_x = 10.0;         // Simulated seconds per video second, in (0, 1e4].
  int fps = 10;                  // Video frames per second, in [1, 120].
  double m_per_px = 0.05;        // Scale of the floor plan [m per pixel], in [0.01, 1].
  std::optional<double> from_s;  // Start of the window [simulated s]; unset: the trial's start.
  std::optional<double> to_s;    // End of the window [simulated s]; unset: the trial's end.
  // The scenario to render; empty: trial.json's scenario_path.
  std::string scenario_path;
  // Write the PNG sequence without trying a video writer first.
  bool png_sequence = false;
  // Progress on stderr: a bar on a terminal, else a line every 10 %.
  bool progress = false;

  // False (with *why = "<field>: <reason>") for a value out of range.
  bool isValid(std::string* why) const;
};

// Colours (BGR) a frame draws with.
inline const cv::Vec3b kReplayFreeBgr{235, 215, 175};    // Observed, nothing in the band.
inline const cv::Vec3b kReplayOccupiedBgr{45, 45, 45};   // Occupied in the flight band.
inline const cv::Vec3b kReplayLabelledBgr{255, 0, 255};  // A labelled voxel (label != none).
inline const cv::Vec3b kReplayPathBgr{255, 128, 0};      // The path flown so far.
inline const cv::Vec3b kReplayVehicleBgr{255, 255, 0};   // The vehicle's disk.
inline const cv::Vec3b kReplayNotFoundBgr{0, 0, 220};    // A person's box before found.
inline const cv::Vec3b kReplayFoundBgr{0, 200, 0};       // A person's box once found.

// One row of trajectory.csv.
struct ReplayPose {
  double time_s = 0;
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  double yaw_rad = 0;
};

// What writeVideo() wrote.
struct ReplayOutput {
  std::string path;    // The video file, or the PNG folder (ending in '/').
  bool video = false;  // False: a PNG sequence (asked for, or no video writer opened).
  int frames = 0;
  double wall_s = 0;
};

class TrialReplay {
 public:
  // Reads trial_dir/trial.json and trajectory.csv, loads the scenario and its world and sets up
  // the camera. Throws InputError naming the file and field for a missing or malformed input, a
  // scenario that cannot be found, an invalid config or a window outside the trial.
  TrialReplay(const std::string& trial_dir, const ReplayConfig& config);
  ~TrialReplay();
  TrialReplay(const TrialReplay&) = delete;
  TrialReplay& operator=(const TrialReplay&) = delete;

  // Why frames may differ from what the trial saw (another build, a changed scenario, missing
  // checkpoints); each once, in the order found. Empty when nothing is known to differ.
  const std::vector<std::string>& warnings() const;

  double startS() const;  // First and last trajectory.csv times.
  double endS() const;
  // Simulated times of the video's frames: from_s, from_s + speed_x / fps, ... up to to_s.
  std::vector<double> frameTimes() const;
  // The vehicle's pose at t_s: linear between the rows around it (yaw the short way round),
  // clamped to the first and last row.
  ReplayPose poseAt(double t_s) const;

  // The frame at simulated time t_s (BGR, even width and height). Throws InputError for a time
  // outside [startS(), endS()] or a checkpoint that cannot be read.
  cv::Mat frame(double t_s);
  // Writes frame(t_s) to png_path. Throws OutputError when it cannot be written.
  void writeFrame(double t_s, const std::string& png_path);
  // Writes every frameTimes() frame: a video (.mp4: fourcc mp4v, .avi: MJPG) at out_path, or,
  // with png_sequence or when no writer opens, out_path without its extension + "_frames/"
  // frame_NNNNNN.png (older frame_*.png there removed first). Throws InputError for another
  // extension, OutputError when the output cannot be written.
  ReplayOutput writeVideo(const std::string& out_path);

  // Layout and mapping, for tests and tools that mark frames.
  const TopView& topView() const;  // World (x, y) to a pixel of the plan = of the frame.
  cv::Rect cameraRect() const;     // Where the camera image lies in a frame.
  int cameraScale() const;         // Its whole scale factor (nearest-neighbour).
  int checkpointLoads() const;     // Checkpoint files read so far (one per map drawn).

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ooe::runner
