#include <handson/scenes/MeshImport.h>
#include <handson/scenes/SceneInstance.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace handson {
namespace {

std::string cacheKey(const PartGeometry& g) {
    std::ostringstream k;
    k.precision(17);
    k << g.type << '|' << g.meshFile << '|' << g.meshUnit;
    for (const auto& [name, value] : g.params)
        k << '|' << name << '=' << value;
    return k.str();
}

}  // namespace

std::shared_ptr<const PartAsset> partAsset(const PartGeometry& geometry) {
    static std::mutex mutex;
    static std::map<std::string, std::weak_ptr<const PartAsset>> cache;
    const std::string key = cacheKey(geometry);
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (auto hit = cache[key].lock()) return hit;
    }
    std::shared_ptr<const PartAsset> model =
        geometry.type == "mesh"
            ? std::make_shared<const PartAsset>(importMesh(geometry.meshFile, geometry.meshUnit))
            : std::make_shared<const PartAsset>(buildLibraryPart(geometry));
    std::lock_guard<std::mutex> lock(mutex);
    cache[key] = model;
    return model;
}

SceneInstance::SceneInstance(const SceneInstance& other)
    : scene_(other.scene_),
      simulation_(std::make_unique<Simulation>(*other.simulation_)),
      parts_(other.parts_) {}

SceneInstance::SceneInstance(const SceneDescription& scene, const HandSettings& settings)
    : scene_(scene) {
    PhysicsSettings physics;
    physics.bench = scene.bench;
    physics.benchHalfExtents = scene.benchSize / 2.0;
    simulation_ = std::make_unique<Simulation>(settings, physics);
    auto add = [&](const SceneObject& o) {
        ScenePart p;
        p.id = o.id;
        p.name = o.name;
        p.asset = partAsset(o.geometry);
        p.colour = o.colour;
        p.fixture = o.fixture;
        p.mass = o.fixture ? 0.0 : (o.mass ? *o.mass : *o.density * p.asset->volume);
        BodyDescription d;
        d.name = o.id;
        d.shape = p.asset->collision;
        d.mass = p.mass;
        d.friction = o.friction;
        d.pose = o.pose;
        // samples no farther apart than a particle's radius on parts the hand handles; fixtures
        // may be large (an engine), so theirs are coarser
        const double maxSpacing = o.fixture ? 0.012 : 0.004;
        const double spacing = std::clamp(std::sqrt(p.asset->mesh.area() / 60000.0),
                                          settings.sampleSpacing, maxSpacing);
        p.simId = simulation_->addPart(d, spacing);
        parts_.push_back(std::move(p));
    };
    // a part that cannot be built (a mesh that is no mesh, a shape too large to sample, a full
    // physics world) is refused where the scene defines it
    auto addLocated = [&](const SceneObject& o) {
        try {
            add(o);
        } catch (const SceneError& e) {
            // a mesh file's own error: said where the scene names that mesh
            if (e.file() == scene.file) throw;
            throw SceneError(scene.file, o.line, o.column, o.field.empty() ? o.id : o.field,
                             std::string("cannot be built: ") + e.what());
        } catch (const std::exception& e) {
            throw SceneError(scene.file, o.line, o.column, o.field.empty() ? o.id : o.field,
                             std::string("cannot be built: ") + e.what());
        }
    };
    for (const SceneObject& o : scene.parts)
        addLocated(o);
    for (const SceneObject& o : scene.fixtures)
        addLocated(o);
    // the threaded fasteners and the tools (docs/fastening.md)
    std::vector<std::pair<int, double>> fitted;  // joints in service, and their torque
    for (const SceneObject& o : scene.parts) {
        try {
            if (o.thread) {
                const Target* into = scene.target(o.threadInto);
                const PartId carrier = o.threadIn.empty() ? -1 : part(o.threadIn).simId;
                const int joint = simulation_->addThreadedJoint(
                    part(o.id).simId, *o.thread, into ? into->pose : Pose{}, carrier);
                if (o.threadFitted) {
                    simulation_->fitThreadedJoint(joint, *o.threadFitted);
                    fitted.emplace_back(joint, *o.threadFitted);
                }
            }
            if (o.tool) simulation_->addTool(part(o.id).simId, *o.tool);
        } catch (const std::exception& e) {
            throw SceneError(scene.file, o.line, o.column, o.field.empty() ? o.id : o.field,
                             std::string("cannot be built: ") + e.what());
        }
    }
    // A trial begins with the scene at rest: its parts settle (Bullet alone, before any hand)
    // and sleep, instead of every part staying awake through the trial's first two seconds
    // (measured: 100 bench parts awake cost 2.2 ms a frame, asleep 0.05).
    simulation_->physics().settle(settings.substep, kRestSeconds);
    // a fastener in service is held by its thread, not by rest: the contacts of its seat pushed
    // it off while the scene settled alone (no fastening pass runs then): fitted again, it
    // stands where its thread has it, still
    for (const auto& [joint, torque] : fitted)
        simulation_->fitThreadedJoint(joint, torque);
}

std::map<std::string, PartId> SceneInstance::movableParts() const {
    std::map<std::string, PartId> out;
    for (const ScenePart& p : parts_)
        if (!p.fixture) out[p.id] = p.simId;
    return out;
}

const ScenePart& SceneInstance::part(const std::string& id) const {
    for (const ScenePart& p : parts_)
        if (p.id == id) return p;
    throw std::out_of_range("no part '" + id + "' in scene " + scene_.name);
}

}  // namespace handson
