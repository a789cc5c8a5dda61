// `ooe replay TRIAL_DIR --out trial.mp4`: a video of a recorded trial (runner/replay.h).
#include <cstdio>
#include <string>

#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/runner/replay.h"

namespace {
namespace cmd_replay {

constexpr const char* kUsage =
    "usage: ooe replay TRIAL_DIR --out FILE.mp4|FILE.avi [--speed X] [--fps N] [--m-per-px M]\n"
    "                  [--from S] [--to S] [--png-sequence] [--scenario FILE]\n"
    "       ooe replay TRIAL_DIR --frame T --png FILE.png [--m-per-px M] [--scenario FILE]\n"
    "\n"
    "Replays a trial folder (trial.json, trajectory.csv, checkpoints/*.map; docs/replay.md) as a\n"
    "video. Each frame: on the left the floor plan (ooe render --top) with the map of the latest\n"
    "checkpoint (observed columns pale, occupied ones in the flight band dark, labelled voxels\n"
    "magenta), the path flown so far (blue), the vehicle (cyan disk and heading) and each "
    "person's\n"
    "ground-truth box (red, green once found online); on the right the camera re-rendered at the\n"
    "vehicle's pose from trajectory.csv; below the simulated time and how many people are found.\n"
    "\n"
    "  --out FILE      .mp4 (fourcc mp4v) or .avi (MJPG); when no video writer opens, PNG frames\n"
    "                  go to FILE without its extension + _frames/ (said on stdout)\n"
    "  --speed X       simulated seconds per video second (default 10)\n"
    "  --fps N         video frames per second (default 10)\n"
    "  --m-per-px M    floor plan scale, in [0.01, 1] (default 0.05)\n"
    "  --from S, --to S  the simulated time window (default: the whole trial)\n"
    "  --png-sequence  write the PNG frames without trying a video writer\n"
    "  --frame T --png FILE  write the one frame at simulated time T as a PNG\n"
    "  --scenario FILE the scenario to render (default: trial.json scenario_path)\n"
    "\n"
    "Says on stderr, once, why frames may differ from what the trial saw: another ooe build,\n"
    "a scenario that resolves differently from trial.json config, missing checkpoint files.\n"
    "Exit status: 0 written, 2 bad input (a missing folder or file, a bad value), 4 the output\n"
    "cannot be written.\n";

double parseTime(const ooe::cli::Args& args, const std::string& key) {
  const double t = args.getDouble(key, 0);
  if (!(t >= 0 && t <= 1e7)) throw ooe::InputError("--" + key + ": must be a time in [0, 1e7] s");
  return t;
}

int runReplay(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "png-sequence"});
  if (args.has("help")) {
    std::printf("%s", kUsage);
    return 0;
  }
  args.allowOnly({"help", "out", "speed", "fps", "m-per-px", "from", "to", "png-sequence", "frame",
                  "png", "scenario"},
                 1);
  const std::string dir = args.positional(0, "TRIAL_DIR");
  ooe::runner::ReplayConfig config;
  config.speed_x = args.getDouble("speed", config.speed_x);
  if (!(config.speed_x > 0 && config.speed_x <= 1e4))
    throw ooe::InputError("--speed: must be in (0, 1e4] simulated seconds per video second");
  const int64_t fps = args.getInt("fps", config.fps);
  if (fps < 1 || fps > 120) throw ooe::InputError("--fps: must be in [1, 120]");
  config.fps = static_cast<int>(fps);
  config.m_per_px = args.getDouble("m-per-px", config.m_per_px);
  if (!(config.m_per_px >= 0.01 && config.m_per_px <= 1))
    throw ooe::InputError("--m-per-px: must be in [0.01, 1]");
  if (args.has("from")) config.from_s = parseTime(args, "from");
  if (args.has("to")) config.to_s = parseTime(args, "to");
  if (config.from_s && config.to_s && *config.to_s < *config.from_s)
    throw ooe::InputError("--to: must not be before --from");
  config.png_sequence = args.has("png-sequence");
  config.scenario_path = args.getOr("scenario", "");
  config.progress = true;

  const bool single = args.has("frame") || args.has("png");
  if (single) {
    if (!args.has("frame") || !args.has("png"))
      throw ooe::InputError("--frame T and --png FILE go together");
    for (const char* k : {"out", "speed", "fps", "from", "to", "png-sequence"})
      if (args.has(k)) throw ooe::InputError(std::string("--") + k + ": not with --frame");
  } else if (!args.has("out")) {
    throw ooe::InputError("--out: required (FILE.mp4 or FILE.avi), or --frame T --png FILE");
  }

  ooe::runner::TrialReplay replay(dir, config);
  for (const auto& w : replay.warnings())
    std::fprintf(stderr, "ooe replay: warning: frames may differ from the trial: %s\n", w.c_str());
  if (single) {
    const double t = parseTime(args, "frame");
    const std::string png = args.require("png");
    if (png.size() < 4 || png.substr(png.size() - 4) != ".png")
      throw ooe::InputError("--png: '" + png + "': must end in .png");
    replay.writeFrame(t, png);
    std::printf("wrote %s: t = %g s\n", png.c_str(), t);
    return 0;
  }
  const std::string out = args.require("out");
  const ooe::runner::ReplayOutput r = replay.writeVideo(out);
  if (!r.video && !config.png_sequence)
    std::printf("no video writer opened for %s: wrote PNG frames instead\n", out.c_str());
  std::printf("wrote %s: %d frames (%.1f s of video at %d fps, %g x), %.1f s\n", r.path.c_str(),
              r.frames, static_cast<double>(r.frames) / config.fps, config.fps, config.speed_x,
              r.wall_s);
  return 0;
}

}  // namespace cmd_replay
}  // namespace

OOE_REGISTER_COMMAND(replay, "a video of a recorded trial: map, path, camera (ooe replay --help)",
                     cmd_replay::runReplay);
