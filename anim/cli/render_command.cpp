// taskanim render: stills, orbit videos and contact sheets of a workcell scene.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/commands.hpp"
#include "anim/video/path_playback.hpp"
#include "anim/render/contact_sheet.hpp"
#include "anim/render/renderer.hpp"
#include "anim/render/text.hpp"
#include "anim/render/view_settings.hpp"
#include "anim/render/workcell_view.hpp"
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

int runRender(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kRenderHelp, stdout);
    return 0;
  }
  std::string scene_path, output, state = "initial", caption, label, path_file;
  std::optional<std::string> camera_text;
  std::optional<Eigen::Vector3d> eye, target;
  std::optional<double> fov, orbit;
  std::optional<int> width, height;
  int samples = 4, fps = 30, crf = 20, sheet = 0, columns = 4;
  std::string preset = "ultrafast";
  render::GeometryShown shown = render::GeometryShown::Visual;
  bool shadows = true, ground = true, deterministic = false, quiet = false, caption_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* name) -> std::optional<std::string> {
      if (i + 1 >= args.size()) return std::nullopt;
      static_cast<void>(name);
      return args[++i];
    };
    auto need = [&](const std::string& name) { return usage(name + " needs a value"); };
    if (a == "-o" || a == "--output") {
      auto v = value("-o");
      if (!v) return need(a);
      output = *v;
    } else if (a == "--size") {
      auto v = value("--size");
      if (!v) return need(a);
      const auto size = toSize(*v, 16, 8192);
      if (!size) return usage("--size '" + *v + "': expected WIDTHxHEIGHT, each within 16 .. 8192");
      width = size->first;
      height = size->second;
    } else if (a == "--state") {
      auto v = value("--state");
      if (!v) return need(a);
      if (*v != "initial" && *v != "goal") return usage("--state '" + *v + "': expected initial or goal");
      state = *v;
    } else if (a == "--show") {
      auto v = value("--show");
      if (!v) return need(a);
      const auto g = render::geometryShownFromString(*v);
      if (!g) return usage("--show '" + *v + "': expected visual, collision or both");
      shown = *g;
    } else if (a == "--camera") {
      auto v = value("--camera");
      if (!v) return need(a);
      camera_text = *v;
    } else if (a == "--eye" || a == "--target") {
      auto v = value("--eye");
      if (!v) return need(a);
      const auto p = toVector(*v);
      if (!p) return usage(a + " '" + *v + "': expected X,Y,Z in metres");
      (a == "--eye" ? eye : target) = *p;
    } else if (a == "--fov") {
      auto v = value("--fov");
      if (!v) return need(a);
      fov = toDouble(*v);
      if (!fov || *fov < 5 || *fov > 120) return usage("--fov '" + *v + "': expected degrees within 5 .. 120");
    } else if (a == "--samples") {
      auto v = value("--samples");
      if (!v) return need(a);
      const auto n = toInt(*v);
      if (!n || (*n != 1 && *n != 2 && *n != 4)) return usage("--samples '" + *v + "': expected 1, 2 or 4");
      samples = *n;
    } else if (a == "--no-shadows") {
      shadows = false;
    } else if (a == "--no-ground") {
      ground = false;
    } else if (a == "--caption") {
      auto v = value("--caption");
      if (!v) return need(a);
      caption = *v;
      caption_given = true;
    } else if (a == "--label") {
      auto v = value("--label");
      if (!v) return need(a);
      label = *v;
    } else if (a == "--orbit") {
      auto v = value("--orbit");
      if (!v) return need(a);
      orbit = toDouble(*v);
      if (!orbit || *orbit <= 0 || *orbit > 3600) return usage("--orbit '" + *v + "': expected seconds in (0, 3600]");
    } else if (a == "--fps" || a == "--crf" || a == "--sheet" || a == "--columns") {
      auto v = value("--fps");
      if (!v) return need(a);
      const auto n = toInt(*v);
      if (a == "--fps") {
        if (!n || *n < 1 || *n > 240) return usage("--fps '" + *v + "': expected 1 .. 240");
        fps = *n;
      } else if (a == "--crf") {
        if (!n || *n < 0 || *n > 51) return usage("--crf '" + *v + "': expected 0 .. 51");
        crf = *n;
      } else if (a == "--sheet") {
        if (!n || *n < 1 || *n > 64) return usage("--sheet '" + *v + "': expected 1 .. 64 snapshots");
        sheet = *n;
      } else {
        if (!n || *n < 1 || *n > 16) return usage("--columns '" + *v + "': expected 1 .. 16");
        columns = *n;
      }
    } else if (a == "--path") {
      auto v = value("--path");
      if (!v) return need(a);
      path_file = *v;
    } else if (a == "--preset") {
      auto v = value("--preset");
      if (!v) return need(a);
      preset = *v;
    } else if (a == "--deterministic") {
      deterministic = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + a + "'");
    } else if (scene_path.empty()) {
      scene_path = a;
    } else {
      return usage("unexpected argument '" + a + "' (one scene file)");
    }
  }
  if (!path_file.empty()) {
    if (output.empty()) return usage("expected -o OUT.mp4 or -o OUT.png");
    if (!endsWith(output, ".mp4") && !endsWith(output, ".png"))
      return usage("-o '" + output + "': the file name must end in .png or .mp4");
    const planner::ManipulationPath path = planner::readManipulationPath(path_file);
    if (scene_path.empty()) scene_path = planner::sceneFileOf(path, path_file);
    const planner::SceneDocument doc = planner::readSceneDocument(scene_path);
    const auto cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
    video::PathPlaybackOptions ro;
    if (width) {
      ro.width = *width;
      ro.height = *height;
    }
    if (endsWith(output, ".mp4") && (ro.width % 2 || ro.height % 2))
      return usage("--size: an H.264 video needs an even width and height");
    ro.fps = fps;
    ro.crf = crf;
    ro.preset = preset;
    ro.deterministic = deterministic;
    ro.caption = caption_given ? caption : cell->name;
    ro.shown = shown;
    ro.view = render::readViewSettings(doc);
    playPath(*cell, path, output, ro, quiet);
    return 0;
  }
  if (scene_path.empty()) return usage("expected a scene file");
  if (output.empty()) return usage("expected -o OUT.png or -o OUT.mp4");
  const bool mp4 = endsWith(output, ".mp4"), png = endsWith(output, ".png");
  if (!mp4 && !png) return usage("-o '" + output + "': the file name must end in .png or .mp4");
  if (mp4 && !orbit) return usage("an .mp4 needs a motion: give --orbit SECONDS");
  if (mp4 && sheet) return usage("--sheet writes a .png contact sheet, not an .mp4");
  if (sheet && !orbit) return usage("--sheet needs --orbit SECONDS (the motion to take snapshots of)");
  if (png && orbit && !sheet) return usage("--orbit with a .png needs --sheet N (or write an .mp4)");
  if (eye.has_value() != target.has_value()) return usage("--eye and --target go together");
  if (!width) {
    width = sheet ? 480 : 1280;
    height = sheet ? 300 : 720;
  }
  if (mp4 && (*width % 2 || *height % 2)) return usage("--size: an H.264 video needs an even width and height");

  const auto started = std::chrono::steady_clock::now();
  const planner::SceneDocument doc = planner::readSceneDocument(scene_path);
  const planner::SceneCheck check = planner::checkSceneDocument(doc, humanik::makeIkSolver);
  if (!check.ok()) {
    for (const auto& p : check.problems) std::fprintf(stderr, "%s\n", p.toString().c_str());
    std::fprintf(stderr, "%s: %zu problem%s; nothing rendered\n", scene_path.c_str(), check.problems.size(),
                 check.problems.size() == 1 ? "" : "s");
    return 1;
  }
  const planner::Workcell& cell = *check.workcell;
  const render::ViewSettings view = render::readViewSettings(doc);

  // Camera: the command line over the scene's view: section over the defaults.
  render::CameraSpec spec = camera_text ? render::CameraSpec::parse(*camera_text) : render::cameraOf(view);
  if (view.fov) spec.fov = *view.fov;
  if (fov) spec.fov = *fov;
  if (eye) {
    spec.eye = eye;
    spec.target = target;
  }
  if (!caption_given) caption = view.caption;

  render::RenderOptions options;
  options.width = *width;
  options.height = *height;
  options.samples = samples;
  options.shadows = shadows;
  options.ground = ground;
  render::Renderer renderer(options);
  render::WorkcellView scene(cell, renderer, shown);
  for (const auto& w : scene.warnings()) std::fprintf(stderr, "render: warning: %s\n", w.c_str());
  const planner::TaskState& task_state = state == "goal" ? cell.goal : cell.initial;
  // Figures' hands that hold the object close onto it (docs/humanik.md).
  const render::FrameContent frame = scene.frame(humanik::withHandsClosed(cell, task_state));
  const Eigen::AlignedBox3d bounds = renderer.bounds(frame, true);
  const double aspect = double(*width) / *height;
  const render::OverlayFonts fonts;
  if (!quiet)
    std::fprintf(stderr, "render: %s, %zu triangles, %dx%d, %dx MSAA%s (%s)\n", scene_path.c_str(),
                 scene.triangleCount(), *width, *height, samples, shadows ? ", shadows" : "",
                 renderer.glInfo().c_str());

  if (png && !sheet) {
    render::Image image;
    renderer.render(frame, spec.resolve(bounds, aspect), image);
    render::drawOverlay(image, {label, std::nullopt, caption}, fonts);
    render::writePng(image, output);
    if (!quiet) std::fprintf(stderr, "wrote %s (%dx%d)\n", output.c_str(), *width, *height);
    return 0;
  }
  if (sheet) {
    std::vector<render::Image> panels(sheet);
    std::vector<std::string> captions;
    ProgressPrinter progress(quiet);
    for (int i = 0; i < sheet; ++i) {
      const double fraction = double(i) / sheet;
      renderer.render(frame, spec.orbit(bounds, aspect, fraction), panels[i]);
      render::drawOverlay(panels[i], {render::panelLabel(i), std::nullopt, ""}, fonts);
      char text[64];
      std::snprintf(text, sizeof text, "t = %.2f s", fraction * *orbit);
      captions.push_back(text);
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      progress({i + 1, sheet, elapsed, (i + 1) / elapsed, (sheet - i - 1) * elapsed / (i + 1)});
    }
    render::SheetOptions sheet_options;
    sheet_options.columns = columns;
    sheet_options.title = caption.empty() ? cell.name : caption;
    render::writePng(render::composeSheet(panels, captions, sheet_options, fonts), output);
    if (!quiet) std::fprintf(stderr, "wrote %s (%d panels)\n", output.c_str(), sheet);
    return 0;
  }

  video::VideoOptions vo;
  vo.width = *width;
  vo.height = *height;
  vo.fps = fps;
  vo.crf = crf;
  vo.preset = preset;
  vo.deterministic = deterministic;
  video::validate(vo);
  const int frames = std::max(1, int(std::lround(*orbit * fps)));
  video::VideoWriter writer(output, vo);
  ProgressPrinter progress(quiet);
  const video::PipelineTimes times = video::renderVideo(
      frames,
      [&](int i, render::Image& image) {
        renderer.render(frame, spec.orbit(bounds, aspect, double(i) / frames), image);
      },
      writer, [&](const video::FrameProgress& p) { progress(p); },
      [&](int i, render::Image& image) {
        render::drawOverlay(image, {"", double(i) / fps, caption}, fonts);
      });
  if (!quiet)
    std::fprintf(stderr,
                 "wrote %s: %d frames, %dx%d, H.264 %s crf %d, in %.2f s (%.1f fps; render %.2f s, encode %.2f s)\n",
                 output.c_str(), frames, *width, *height, preset.c_str(), crf, times.total, frames / times.total,
                 times.render, times.encode);
  return 0;
}

}  // namespace taskanim::cli
