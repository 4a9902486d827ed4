#pragma once
// Scene and task files (docs/scene-format.md): a versioned JSON format with parts (a primitive
// from the part library or a mesh file; mass or density; friction; pose; colour), static
// fixtures, targets and tasks. The loader checks everything and reports the first problem with
// the file, line, column, field and what was expected; a file with any problem is refused whole.

#include <handson/core/Task.h>
#include <handson/scenes/Json.h>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace handson {

constexpr int kSceneFormatVersion = 1;
constexpr const char* kSceneFormatName = "handson-scene";

/// What a scene may hold: beyond these a number is refused where it stands, by the loader (and
/// so by `validate`) as by `run`.
namespace scene_limits {
constexpr double kMaxPosition = 50.0;      ///< m from the origin (the physics covers +-100 m)
constexpr double kMaxDimension = 10.0;     ///< m, any length of a part's shape
constexpr double kMaxCount = 1000.0;       ///< a count parameter of a shape (teeth ...)
constexpr double kMinMass = 1e-4;          ///< kg (0.1 g)
constexpr double kMaxMass = 10000.0;       ///< kg
constexpr double kMinDensity = 1.0;        ///< kg/m^3
constexpr double kMaxDensity = 1e5;        ///< kg/m^3
constexpr double kMaxTimeLimit = 86400.0;  ///< s, a task's time limit
constexpr double kMaxToleranceMm = 1000.0;
constexpr double kMaxBenchSize = 100.0;     ///< m
constexpr std::size_t kMaxObjects = 10000;  ///< parts and fixtures together
}  // namespace scene_limits

/// Folders a scene's mesh paths may point into besides the scene's own folder:
/// $HANDSON_MESH_PATH, folders separated by ':'.
std::vector<std::string> meshLibraryFolders();

/// What a part is made of: a library shape and its parameters (metres), or a mesh file.
struct PartGeometry {
    std::string type;                      ///< "box", "hex_bolt", ..., or "mesh"
    std::map<std::string, double> params;  ///< every parameter of the type, defaults filled in
    std::string meshFile;                  ///< for "mesh": absolute, or resolved against the scene
    double meshUnit = 1.0;                 ///< for "mesh": file unit to metres (mm: 0.001)
};

/// One entry of a scene file's parts (or fixtures), as the file says it, located for messages.
/// SceneInstance builds it into a ScenePart.
struct SceneObject {
    std::string id;
    std::string name;  ///< what the trainee reads; the id when not given
    PartGeometry geometry;
    std::optional<double> mass;     ///< kg
    std::optional<double> density;  ///< kg/m^3 (one of mass and density)
    double friction = 0.6;
    Pose pose;
    std::array<double, 3> colour{0.7, 0.7, 0.72};  ///< linear RGB, 0..1
    bool fixture = false;                          ///< static: the bench's furniture
    /// a threaded fastener (docs/fastening.md): its thread, the target whose pose is its seated
    /// pose (`threadInto`) and the part or fixture the hole is cut in (`threadIn`, may be empty)
    std::optional<FastenerSpec> thread;
    std::string threadInto, threadIn;
    /// N·m: the fastener is in service, seated in its feature and tightened to this (a bolt to
    /// be taken out); empty: it starts free
    std::optional<double> threadFitted;
    std::optional<ToolSpec> tool;  ///< a tool whose drive engages fasteners' heads
    int line = 0;                  ///< where it is defined
    int column = 0;
    std::string field;  ///< e.g. "parts[3]", for messages
};

/// The scene file's camera: where a trainee stands and looks (the view's CameraPreset::Trainee
/// uses it; the other presets are placed from it).
struct SceneCamera {
    Vec3 eye{0.0, 0.55, 0.75};
    Vec3 target{0.0, 0.05, 0.0};
};

struct SceneDescription {
    std::string file;   ///< where it was read from
    std::string name;   ///< id, e.g. "workbench"
    std::string title;  ///< what the trainee reads
    std::string description;
    SceneCamera camera;
    bool bench = true;
    Vec3 benchSize{1.6, 0.04, 0.9};  ///< m, the bench's box; its top is y = 0
    std::vector<SceneObject> parts;
    std::vector<SceneObject> fixtures;
    std::vector<Target> targets;
    std::vector<Task> tasks;

    const SceneObject* part(const std::string& id) const;
    const Target* target(const std::string& id) const;
    const Task* task(const std::string& id) const;
};

/// Reads and checks a scene file. Throws SceneError with the location of the first problem.
SceneDescription loadScene(const std::string& path);
/// The same from text (`file` names it in messages; mesh paths resolve against its folder).
SceneDescription parseScene(const std::string& text, const std::string& file);

}  // namespace handson
