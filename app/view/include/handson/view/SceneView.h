#pragma once
// The 3-D view of a scene, drawn with VTK: parts with their materials under a light kit, the
// bench and fixtures, both hands' skinned meshes deformed every frame, the task's targets as
// translucent ghosts that turn green when their step is done, and overlays a trainer switches on
// (skin particles, bone capsules, contacts with normals, each part's grasp state, the opposing
// contact pair that made the grasp). The GUI shows it in a QVTKOpenGLNativeWidget; handson-cli
// render and the tests draw it offscreen. VTK's headers stay in SceneView.cpp.

#include <handson/core/Math.h>

#include <memory>
#include <string>
#include <vector>

class vtkRenderer;
class vtkRenderWindow;

namespace handson {

class SceneInstance;
class TaskRunner;
struct Task;

namespace view {

struct Overlays {
    bool particles = false;   ///< the skin particles, as small spheres
    bool bones = false;       ///< the skeleton's capsules
    bool contacts = false;    ///< contact points with their normals
    bool graspState = false;  ///< parts coloured free, touched, grasped, bound
    bool graspPair = false;   ///< the opposing contact pair of each held part

    /// "particles,bones,contacts,grasp,pair", "all" or "none"; throws std::invalid_argument
    /// naming an unknown one.
    static Overlays parse(const std::string& list);
    std::string names() const;  ///< the inverse of parse ("none" when none)
    bool any() const { return particles || bones || contacts || graspState || graspPair; }
};

enum class CameraPreset {
    Trainee,   ///< the scene's camera: where a trainee stands
    Overview,  ///< higher and farther back, the whole bench
    CloseUp,   ///< close to the current step's part (or the scene's target)
};
/// "trainee", "overview", "closeup"; throws std::invalid_argument.
CameraPreset cameraPresetFromName(const std::string& name);

/// The colour a part's grasp state gets in the grasp overlay (RGB, 0-1).
std::array<double, 3> graspStateColour(int state);

class SceneView {
  public:
    SceneView();
    ~SceneView();
    SceneView(const SceneView&) = delete;
    SceneView& operator=(const SceneView&) = delete;

    /// Builds the view of `instance` (its parts, fixtures, bench) and of `task`'s targets.
    /// Replaces whatever was shown. The instance must outlive the view's updates.
    void setScene(const SceneInstance& instance, const Task* task);
    /// Follows the simulation: part poses, the hands' skin, the targets' states (from
    /// `runner`, when given) and the overlays.
    void update(const SceneInstance& instance, const TaskRunner* runner);
    void setOverlays(const Overlays& overlays);
    const Overlays& overlays() const;
    /// The depth cues a desktop user needs to place the hand (on by default): the hands'
    /// shadows on the bench, the palm's drop line to it, and parts the hand touches or holds
    /// lit up.
    void setDepthCues(bool on);
    /// Points the camera. CloseUp looks at `focus` (world, m) when given a runner's current part.
    /// Trainee and Overview are fitted to the view's shape at every render: moved back along
    /// their line of sight until the task's parts and targets fit the view's width and height
    /// (never closer than the preset), for as long as the user leaves the camera there.
    void setCamera(CameraPreset preset, const SceneInstance& instance, const TaskRunner* runner);

    /// The renderer, to add to a render window (the GUI's widget).
    vtkRenderer* renderer();
    /// Draws into an offscreen window of `width` x `height` and writes a PNG. The first call
    /// makes the window; later calls reuse it (DESIGN.md §5). Needs an X display
    /// (handson::ensureDisplay). Throws std::runtime_error when the file cannot be written.
    void renderToPng(const std::string& file, int width, int height);
    /// Draws offscreen as renderToPng does, without writing: for the benchmarks.
    void renderOffscreen(int width, int height);

    /// Actors shown (parts, ghosts, hands, overlays): for the tests.
    int visibleActors() const;
    /// Whether the room's floor is drawn (it is while a part lies on it).
    bool floorShown() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace view
}  // namespace handson
