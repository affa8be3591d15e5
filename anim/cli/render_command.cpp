// taskanim render: stills, orbit videos and contact sheets of a workcell scene.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/commands.hpp"
#include "anim/cli/option_table.hpp"
#include "anim/render/contact_sheet.hpp"
#include "anim/render/renderer.hpp"
#include "anim/render/text.hpp"
#include "anim/render/view_settings.hpp"
#include "anim/render/workcell_view.hpp"
#include "anim/video/path_playback.hpp"
#include "anim/video/pipeline.hpp"
#include "humanik/figure.hpp"
#include "planner/core/error.hpp"
#include "planner/core/manipulation_path.hpp"
#include "planner/scene/scene_io.hpp"
#include "planner/scene/workcell.hpp"

namespace taskanim::cli {
namespace {

const char* kRenderHelp =
    "usage: taskanim render SCENE.yaml -o OUT.png|OUT.mp4 [options]\n"
    "       taskanim render --path RESULT.json -o OUT.mp4|OUT.png [options]\n\n"
    "Renders a workcell scene offscreen (OSMesa; no display needed): a PNG still of the initial\n"
    "(or goal) state, an MP4 (H.264) of the camera orbiting it, or a contact sheet of snapshots\n"
    "along the orbit. Progress goes to stderr.\n\n"
    "output:\n"
    "  -o, --output FILE    .png (still or contact sheet) or .mp4 (needs --orbit)\n"
    "  --size WxH           image size in pixels (default 1280x720; sheet panels 480x300)\n"
    "  --state NAME         initial (default) or goal\n"
    "  --show WHAT          visual (default), collision (what the planner collides with, in orange),\n"
    "                       or both (the collision shapes translucent over the visuals)\n"
    "camera (default: the scene's view: section, else iso):\n"
    "  --camera VIEW        iso, front, side, back, top, or AZIMUTH,ELEVATION in degrees\n"
    "  --eye X,Y,Z --target X,Y,Z   a look-at camera (metres, world frame)\n"
    "  --fov DEG            vertical field of view (default 35)\n"
    "look:\n"
    "  --samples N          MSAA samples 1, 2 or 4 (default 4)\n"
    "  --no-shadows         no shadow map\n"
    "  --no-ground          no ground plane\n"
    "  --caption TEXT       caption at the bottom (default: the scene's view caption, or none)\n"
    "  --label TEXT         panel label at the top left of a still, e.g. \"(a)\"\n"
    "manipulation paths (from taskanim plan2d):\n"
    "  --path FILE          play the path: an MP4 of it, or a .png contact sheet of its grasps\n"
    "                       and regrasps (the scene is the one the path names unless given)\n"
    "orbit, video and sheets:\n"
    "  --orbit SECONDS      one full turn of the camera in this time\n"
    "  --fps N              frames per second (default 30)\n"
    "  --crf N              x264 quality, 0 lossless .. 51 (default 20)\n"
    "  --preset NAME        x264 preset, ultrafast .. veryslow (default ultrafast; veryfast: smaller files)\n"
    "  --deterministic      single-threaded encoder, bit-exact container: same input, same bytes\n"
    "  --sheet N            with --orbit and a .png: a contact sheet of N snapshots along the orbit\n"
    "  --columns N          columns of the contact sheet (default 4)\n"
    "  --quiet              no progress on stderr\n\n"
    "exit status: 0 written, 1 the scene or rendering failed (nothing written), 2 usage error\n"
    "formats: docs/formats.md (the view: section), docs/rendering.md\n";

int usage(const std::string& message) {
  return usageError("render", message);
}

}  // namespace

namespace {

struct RenderCli {
  std::string scene_path, output, state = "initial", caption, label, path_file;
  std::optional<std::string> camera_text;
  std::optional<Eigen::Vector3d> eye, target;
  std::optional<double> fov, orbit;
  std::optional<int> width, height;
  int samples = 4, fps = 30, crf = 20, sheet = 0, columns = 4;
  std::string preset = "ultrafast";
  render::GeometryShown shown = render::GeometryShown::Visual;
  bool shadows = true, ground = true, deterministic = false, quiet = false, caption_given = false;
};

// The whole-number options.
std::string takeCount(const std::string& a, const std::string& v, RenderCli& o) {
  const auto n = toInt(v);
  if (a == "--fps") {
    if (!n || *n < 1 || *n > 240) return "--fps '" + v + "': expected 1 .. 240";
    o.fps = *n;
  } else if (a == "--crf") {
    if (!n || *n < 0 || *n > 51) return "--crf '" + v + "': expected 0 .. 51";
    o.crf = *n;
  } else if (a == "--sheet") {
    if (!n || *n < 1 || *n > 64) return "--sheet '" + v + "': expected 1 .. 64 snapshots";
    o.sheet = *n;
  } else {
    if (!n || *n < 1 || *n > 16) return "--columns '" + v + "': expected 1 .. 16";
    o.columns = *n;
  }
  return std::string();
}

// One option that takes a value `v`: why it cannot, or "" once it is taken.
std::string takeValue(const std::string& a, const std::string& v, RenderCli& o) {
  if (a == "-o" || a == "--output") {
    o.output = v;
  } else if (a == "--size") {
    const auto size = toSize(v, 16, 8192);
    if (!size) return "--size '" + v + "': expected WIDTHxHEIGHT, each within 16 .. 8192";
    o.width = size->first;
    o.height = size->second;
  } else if (a == "--state") {
    if (v != "initial" && v != "goal") return "--state '" + v + "': expected initial or goal";
    o.state = v;
  } else if (a == "--show") {
    const auto g = render::geometryShownFromString(v);
    if (!g) return "--show '" + v + "': expected visual, collision or both";
    o.shown = *g;
  } else if (a == "--camera") {
    o.camera_text = v;
  } else if (a == "--eye" || a == "--target") {
    const auto p = toVector(v);
    if (!p) return a + " '" + v + "': expected X,Y,Z in metres";
    (a == "--eye" ? o.eye : o.target) = *p;
  } else if (a == "--fov") {
    o.fov = toDouble(v);
    if (!o.fov || *o.fov < 5 || *o.fov > 120) return "--fov '" + v + "': expected degrees within 5 .. 120";
  } else if (a == "--samples") {
    const auto n = toInt(v);
    if (!n || (*n != 1 && *n != 2 && *n != 4)) return "--samples '" + v + "': expected 1, 2 or 4";
    o.samples = *n;
  } else if (a == "--caption") {
    o.caption = v;
    o.caption_given = true;
  } else if (a == "--label") {
    o.label = v;
  } else if (a == "--orbit") {
    o.orbit = toDouble(v);
    if (!o.orbit || *o.orbit <= 0 || *o.orbit > 3600) return "--orbit '" + v + "': expected seconds in (0, 3600]";
  } else if (a == "--path") {
    o.path_file = v;
  } else if (a == "--preset") {
    o.preset = v;
  } else {
    return takeCount(a, v, o);
  }
  return std::string();
}

const char* const kValueOptions[] = {"-o,--output", "--size", "--state",   "--show",    "--camera", "--eye",
                                     "--target",    "--fov",  "--samples", "--caption", "--label",  "--orbit",
                                     "--fps",       "--crf",  "--sheet",   "--columns", "--path",   "--preset"};

// The option table: a usage error's exit status, or nothing when the arguments are sound.
std::optional<int> parseRenderOptions(const Args& args, RenderCli& o) {
  OptionTable table("render", "unknown option '%s'", "unexpected argument '%s' (one scene file)");
  for (const char* names : kValueOptions) {
    const std::string name = std::string(names).substr(std::string(names).rfind(',') + 1);
    table.value(names, [name, &o](const std::string& v) { return takeValue(name, v, o); });
  }
  table.flag("--no-shadows", o.shadows, false);
  table.flag("--no-ground", o.ground, false);
  table.flag("--deterministic", o.deterministic);
  table.flag("--quiet", o.quiet);
  table.positional("scene", o.scene_path);
  return table.parse(args);
}

// The camera: the command line over the scene's view: section over the defaults. A --camera
// view replaces the scene's direction and its look-at camera; the field of view stays the
// scene's unless --fov says.
render::CameraSpec cameraSpec(const RenderCli& o, render::ViewSettings view) {
  if (o.camera_text) {
    const render::CameraSpec named = render::CameraSpec::parse(*o.camera_text);
    view.top = named.top;
    view.azimuth = named.azimuth;
    view.elevation = named.elevation;
    view.eye.reset();
    view.target.reset();
  }
  if (o.fov) view.fov = o.fov;
  if (o.eye) view.eye = o.eye, view.target = o.target;
  return render::cameraOf(view);
}

// --path: a saved manipulation path as a video or a contact sheet.
int renderSavedPath(RenderCli& o) {
  if (o.output.empty()) return usage("expected -o OUT.mp4 or -o OUT.png");
  if (!endsWith(o.output, ".mp4") && !endsWith(o.output, ".png"))
    return usage("-o '" + o.output + "': the file name must end in .png or .mp4");
  const planner::ManipulationPath path = planner::readManipulationPath(o.path_file);
  if (o.scene_path.empty()) o.scene_path = planner::sceneFileOf(path, o.path_file);
  const planner::SceneDocument doc = planner::readSceneDocument(o.scene_path);
  const auto cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
  video::PathPlaybackOptions ro;
  if (o.width) {
    ro.width = *o.width;
    ro.height = *o.height;
  }
  if (endsWith(o.output, ".mp4") && (ro.width % 2 || ro.height % 2))
    return usage("--size: an H.264 video needs an even width and height");
  ro.fps = o.fps;
  ro.crf = o.crf;
  ro.preset = o.preset;
  ro.deterministic = o.deterministic;
  ro.caption = o.caption_given ? o.caption : cell->name;
  ro.shown = o.shown;
  ro.view = render::readViewSettings(doc);
  if (o.camera_text || o.eye || o.fov) ro.camera = cameraSpec(o, ro.view);
  playPath(*cell, path, o.output, ro, o.quiet);
  return 0;
}

// What the output asks for, checked before any work: a usage error's exit status, or nothing.
std::optional<int> checkSceneOutput(RenderCli& o) {
  if (o.scene_path.empty()) return usage("expected a scene file");
  if (o.output.empty()) return usage("expected -o OUT.png or -o OUT.mp4");
  const bool mp4 = endsWith(o.output, ".mp4"), png = endsWith(o.output, ".png");
  if (!mp4 && !png) return usage("-o '" + o.output + "': the file name must end in .png or .mp4");
  if (mp4 && !o.orbit) return usage("an .mp4 needs a motion: give --orbit SECONDS");
  if (mp4 && o.sheet) return usage("--sheet writes a .png contact sheet, not an .mp4");
  if (o.sheet && !o.orbit) return usage("--sheet needs --orbit SECONDS (the motion to take snapshots of)");
  if (png && o.orbit && !o.sheet) return usage("--orbit with a .png needs --sheet N (or write an .mp4)");
  if (o.eye.has_value() != o.target.has_value()) return usage("--eye and --target go together");
  if (!o.width) {
    o.width = o.sheet ? 480 : 1280;
    o.height = o.sheet ? 300 : 720;
  }
  if (mp4 && (*o.width % 2 || *o.height % 2)) return usage("--size: an H.264 video needs an even width and height");
  return std::nullopt;
}


// A scene's state drawn once, ready for stills, sheets and orbit videos.
struct SceneShot {
  render::Renderer& renderer;
  const render::FrameContent& frame;
  const render::CameraSpec& spec;
  Eigen::AlignedBox3d bounds;
  double aspect;
  const render::OverlayFonts& fonts;
};

int writeStill(const RenderCli& o, const SceneShot& shot) {
  render::Image image;
  shot.renderer.render(shot.frame, shot.spec.resolve(shot.bounds, shot.aspect), image);
  render::drawOverlay(image, {o.label, std::nullopt, o.caption}, shot.fonts);
  render::writePng(image, o.output);
  if (!o.quiet) std::fprintf(stderr, "wrote %s (%dx%d)\n", o.output.c_str(), *o.width, *o.height);
  return 0;
}

int writeOrbitSheet(const RenderCli& o, const SceneShot& shot, const std::string& title,
                    std::chrono::steady_clock::time_point started) {
  std::vector<render::Image> panels(o.sheet);
  std::vector<std::string> captions;
  ProgressPrinter progress(o.quiet);
  for (int i = 0; i < o.sheet; ++i) {
    const double fraction = double(i) / o.sheet;
    shot.renderer.render(shot.frame, shot.spec.orbit(shot.bounds, shot.aspect, fraction), panels[i]);
    render::drawOverlay(panels[i], {render::panelLabel(i), std::nullopt, ""}, shot.fonts);
    char text[64];
    std::snprintf(text, sizeof text, "t = %.2f s", fraction * *o.orbit);
    captions.push_back(text);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    progress({i + 1, o.sheet, elapsed, (i + 1) / elapsed, (o.sheet - i - 1) * elapsed / (i + 1)});
  }
  render::SheetOptions sheet_options;
  sheet_options.columns = o.columns;
  sheet_options.title = title;
  render::writePng(render::composeSheet(panels, captions, sheet_options, shot.fonts), o.output);
  if (!o.quiet) std::fprintf(stderr, "wrote %s (%d panels)\n", o.output.c_str(), o.sheet);
  return 0;
}

int writeOrbitVideo(const RenderCli& o, const SceneShot& shot) {
  video::VideoOptions vo;
  vo.width = *o.width;
  vo.height = *o.height;
  vo.fps = o.fps;
  vo.crf = o.crf;
  vo.preset = o.preset;
  vo.deterministic = o.deterministic;
  video::validate(vo);
  const int frames = std::max(1, int(std::lround(*o.orbit * o.fps)));
  video::VideoWriter writer(o.output, vo);
  ProgressPrinter progress(o.quiet);
  const video::PipelineTimes times = video::renderVideo(
      frames,
      [&](int i, render::Image& image) {
        shot.renderer.render(shot.frame, shot.spec.orbit(shot.bounds, shot.aspect, double(i) / frames), image);
      },
      writer, [&](const video::FrameProgress& p) { progress(p); },
      [&](int i, render::Image& image) {
        render::drawOverlay(image, {"", double(i) / o.fps, o.caption}, shot.fonts);
      });
  if (!o.quiet)
    std::fprintf(stderr,
                 "wrote %s: %d frames, %dx%d, H.264 %s crf %d, in %.2f s (%.1f fps; render %.2f s, encode %.2f s)\n",
                 o.output.c_str(), frames, *o.width, *o.height, o.preset.c_str(), o.crf, times.total,
                 frames / times.total, times.render, times.encode);
  return 0;
}

// A scene: a still, a contact sheet of an orbit, or an orbit video.
int renderScene(RenderCli& o) {
  if (auto status = checkSceneOutput(o)) return *status;
  const auto started = std::chrono::steady_clock::now();
  const planner::SceneDocument doc = planner::readSceneDocument(o.scene_path);
  const planner::SceneCheck check = planner::checkSceneDocument(doc, humanik::makeIkSolver, false);  // no notes shown
  if (!check.ok()) {
    for (const auto& p : check.problems) std::fprintf(stderr, "%s\n", p.toString().c_str());
    std::fprintf(stderr, "%s: %zu problem%s; nothing rendered\n", o.scene_path.c_str(), check.problems.size(),
                 check.problems.size() == 1 ? "" : "s");
    return 1;
  }
  const planner::Workcell& cell = *check.workcell;
  const render::ViewSettings view = render::readViewSettings(doc);
  const render::CameraSpec spec = cameraSpec(o, view);
  if (!o.caption_given) o.caption = view.caption;
  render::RenderOptions options;
  options.width = *o.width;
  options.height = *o.height;
  options.samples = o.samples;
  options.shadows = o.shadows;
  options.ground = o.ground;
  render::Renderer renderer(options);
  render::WorkcellView scene(cell, renderer, o.shown);
  for (const auto& w : scene.warnings()) std::fprintf(stderr, "render: warning: %s\n", w.c_str());
  const planner::TaskState& task_state = o.state == "goal" ? cell.goal : cell.initial;
  // Figures' hands that hold the object close onto it (docs/humanik.md).
  const render::FrameContent frame = scene.frame(humanik::withHandsClosed(cell, task_state));
  const render::OverlayFonts fonts;
  const SceneShot shot{renderer, frame, spec, renderer.bounds(frame, true), double(*o.width) / *o.height, fonts};
  if (!o.quiet)
    std::fprintf(stderr, "render: %s, %zu triangles, %dx%d, %dx MSAA%s (%s)\n", o.scene_path.c_str(),
                 scene.triangleCount(), *o.width, *o.height, o.samples, o.shadows ? ", shadows" : "",
                 renderer.glInfo().c_str());
  if (endsWith(o.output, ".png") && !o.sheet) return writeStill(o, shot);
  if (o.sheet) return writeOrbitSheet(o, shot, o.caption.empty() ? cell.name : o.caption, started);
  return writeOrbitVideo(o, shot);
}

}  // namespace

int runRender(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kRenderHelp, stdout);
    return 0;
  }
  RenderCli o;
  if (auto status = parseRenderOptions(args, o)) return *status;
  if (!o.path_file.empty()) return renderSavedPath(o);
  return renderScene(o);
}

}  // namespace taskanim::cli
