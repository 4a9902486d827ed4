#pragma once
// A scene made real: its parts built (library shapes or imported meshes), given their masses
// and put into a Simulation with the bench, ready for the hands and the task runner.

#include <handson/core/Simulation.h>
#include <handson/scenes/PartLibrary.h>
#include <handson/scenes/Scene.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace handson {

/// One part of a running scene: the scene file's ids and looks joined to its asset and its id
/// in the simulation.
struct ScenePart {
    std::string id;
    std::string name;
    PartId simId = -1;
    std::shared_ptr<const PartAsset> asset;  ///< its render mesh and collision shape
    std::array<double, 3> colour{};
    bool fixture = false;
    double mass = 0.0;  ///< kg (0 for fixtures)
};

/// Builds the asset of a part: a library shape, or an imported mesh (CAD import). Identical
/// geometries are built once and shared (and so share their surface samples and kd-tree).
/// Throws SceneError (for mesh import problems, naming the file) or std::invalid_argument.
std::shared_ptr<const PartAsset> partAsset(const PartGeometry& geometry);

/// The longest a new scene settles before its trial begins (s; Bullet puts a body to sleep
/// after 2 s below its thresholds): what has not come to rest by then begins awake.
constexpr double kRestSeconds = 4.0;

class SceneInstance {
  public:
    explicit SceneInstance(const SceneDescription& scene, const HandSettings& settings = {});
    /// `other` in its state now: its simulation copied (Simulation's copy), its parts' assets
    /// shared.
    SceneInstance(const SceneInstance& other);
    SceneInstance& operator=(const SceneInstance&) = delete;

    Simulation& simulation() { return *simulation_; }
    const Simulation& simulation() const { return *simulation_; }
    const SceneDescription& description() const { return scene_; }
    const std::vector<ScenePart>& parts() const { return parts_; }
    /// Every movable part's simulation id, by its scene id (what a TaskRunner needs).
    std::map<std::string, PartId> movableParts() const;
    /// The part with scene id `id`; throws std::out_of_range.
    const ScenePart& part(const std::string& id) const;

  private:
    SceneDescription scene_;
    std::unique_ptr<Simulation> simulation_;
    std::vector<ScenePart> parts_;
};

}  // namespace handson
