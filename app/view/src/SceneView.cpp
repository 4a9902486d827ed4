#include <handson/view/SceneView.h>

#include <handson/core/HandModel.h>
#include <handson/core/Simulation.h>
#include <handson/core/TaskRunner.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/snapshot/WindowPng.h>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkLight.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace handson::view {
namespace {

template <class T>
using Ptr = vtkSmartPointer<T>;

constexpr std::array<double, 3> kGhost{0.55, 0.72, 1.0};
constexpr std::array<double, 3> kGhostDone{0.2, 0.85, 0.35};
constexpr std::array<double, 3> kSkin{0.93, 0.75, 0.64};
// the bench top is flat and lit from one direction: drawn in the colour it has under the light
constexpr std::array<double, 3> kBench{0.694, 0.533, 0.376};
// the room's floor under the bench (PhysicsSettings::floor), unlit, a cool grey
constexpr std::array<double, 3> kFloor{0.36, 0.37, 0.39};
constexpr double kFloorHalf = 6.0;  // m each way
// the hand's shadow on the bench: the bench's colour darkened (opaque: no sorting)
constexpr std::array<double, 3> kShadow{0.30, 0.235, 0.175};
constexpr double kShadowLift = 0.0008;  // m above the bench top (no z-fighting)
constexpr double kCameraAngle = 40.0;   // degrees, vertical
constexpr double kFitMargin = 0.92;     // the work area fills at most this share of the view
// shading of parts under the one light (a headlight): faces turned from the viewer keep an
// ambient share of their colour, the touched and held ones more
constexpr double kAmbient = 0.28, kAmbientTouched = 0.55, kDiffuse = 0.78;

/// Poses an actor: its user matrix (made on first use, then only overwritten: this runs for
/// every part on every frame).
void setPose(vtkActor* actor, const Pose& pose) {
    vtkMatrix4x4* m = actor->GetUserMatrix();
    if (!m) {
        vtkNew<vtkMatrix4x4> fresh;
        actor->SetUserMatrix(fresh);
        m = actor->GetUserMatrix();
    }
    const Transform t = pose.toTransform();
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c)
            m->SetElement(r, c, t.matrix()(r, c));
    }
    actor->Modified();
}

Ptr<vtkPolyData> polyOf(const RenderMesh& mesh) {
    auto points = Ptr<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vec3& v = mesh.vertices[i];
        points->SetPoint(static_cast<vtkIdType>(i), v.x(), v.y(), v.z());
    }
    auto cells = Ptr<vtkCellArray>::New();
    for (const auto& tri : mesh.triangles) {
        const vtkIdType ids[3] = {tri[0], tri[1], tri[2]};
        cells->InsertNextCell(3, ids);
    }
    auto poly = Ptr<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(cells);
    return poly;
}

/// A shaded actor of a closed mesh: normals split at sharp edges (30 degrees) unless `smooth`.
Ptr<vtkActor> meshActor(const Ptr<vtkPolyData>& poly, const std::array<double, 3>& colour,
                        bool smooth = false) {
    auto normals = Ptr<vtkPolyDataNormals>::New();
    normals->SetInputData(poly);
    normals->SetFeatureAngle(30.0);
    normals->SetSplitting(!smooth);
    normals->ConsistencyOff();
    normals->AutoOrientNormalsOff();
    auto mapper = Ptr<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(normals->GetOutputPort());
    auto actor = Ptr<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->GetProperty()->SetSpecular(0.25);
    actor->GetProperty()->SetSpecularPower(30.0);
    actor->GetProperty()->SetDiffuse(kDiffuse);
    actor->GetProperty()->SetAmbient(kAmbient);
    return actor;
}

/// Points and lines drawn over the scene (overlays), rebuilt every update.
struct Lines {
    Ptr<vtkPoints> points = Ptr<vtkPoints>::New();
    Ptr<vtkCellArray> verts = Ptr<vtkCellArray>::New();
    Ptr<vtkCellArray> lines = Ptr<vtkCellArray>::New();
    Ptr<vtkUnsignedCharArray> colours = Ptr<vtkUnsignedCharArray>::New();
    Ptr<vtkPolyData> poly = Ptr<vtkPolyData>::New();
    Ptr<vtkActor> actor = Ptr<vtkActor>::New();

    Lines(double pointSize, double lineWidth) {
        colours->SetNumberOfComponents(3);
        colours->SetName("colour");
        poly->SetPoints(points);
        poly->SetVerts(verts);
        poly->SetLines(lines);
        poly->GetPointData()->SetScalars(colours);
        auto mapper = Ptr<vtkPolyDataMapper>::New();
        mapper->SetInputData(poly);
        mapper->SetScalarModeToUsePointData();
        mapper->SetColorModeToDirectScalars();
        actor->SetMapper(mapper);
        actor->GetProperty()->SetPointSize(static_cast<float>(pointSize));
        actor->GetProperty()->SetLineWidth(static_cast<float>(lineWidth));
        actor->GetProperty()->SetRenderPointsAsSpheres(true);
        actor->GetProperty()->SetRenderLinesAsTubes(true);
        actor->GetProperty()->LightingOff();
        actor->PickableOff();
    }
    void clear() {
        points->Reset();
        verts->Reset();
        lines->Reset();
        colours->Reset();
    }
    vtkIdType add(const Vec3& p, const std::array<unsigned char, 3>& c) {
        colours->InsertNextTypedTuple(c.data());
        return points->InsertNextPoint(p.x(), p.y(), p.z());
    }
    void point(const Vec3& p, const std::array<unsigned char, 3>& c) {
        const vtkIdType id = add(p, c);
        verts->InsertNextCell(1, &id);
    }
    void line(const Vec3& a, const Vec3& b, const std::array<unsigned char, 3>& c) {
        const vtkIdType ids[2] = {add(a, c), add(b, c)};
        lines->InsertNextCell(2, ids);
    }
    void done() {
        points->Modified();
        verts->Modified();
        lines->Modified();
        colours->Modified();
        poly->Modified();
    }
};

struct PartActor {
    PartId sim = -1;
    std::string id;
    Ptr<vtkActor> actor;
    std::array<double, 3> colour{};
    bool fixture = false;
};

// A target's ghost: the part's mesh, see-through. Drawn in the opaque pass after everything
// else (front faces only, blended over what is already drawn): VTK's own translucent pass is
// order-independent translucency, whose full-screen buffers cost a software rasteriser more
// than the rest of the frame. Front faces of one colour blend the same in any order.
struct Ghost {
    std::size_t step = 0;
    Ptr<vtkActor> actor;
};

struct HandActor {
    const HandModel* model = nullptr;
    Ptr<vtkPoints> points;
    Ptr<vtkPolyData> poly;
    Ptr<vtkActor> actor;
    // its shadow: the same triangles with every vertex dropped onto the bench
    Ptr<vtkPoints> shadowPoints;
    Ptr<vtkPolyData> shadowPoly;
    Ptr<vtkActor> shadow;
};

/// The camera of a preset fitted to the view's shape: moved back along its line of sight until
/// the work area (the task's parts where they rest and its targets) fits both the view's height
/// and its width, never closer than the preset. Keeps fitting while the user leaves the camera
/// where the fit put it.
struct CameraFit {
    bool active = false;
    Vec3 eye = Vec3::Zero(), target = Vec3::Zero();
    std::vector<Vec3> corners;   ///< of the work area
    Vec3 placed = Vec3::Zero();  ///< where the last fit put the camera
    double aspect = 0.0;         ///< the aspect it was fitted to

    /// The eye for a view of `viewAspect` (width / height).
    Vec3 eyeFor(double viewAspect) const {
        const Vec3 back = (eye - target).normalized();
        const Vec3 forward = -back;
        Vec3 right = forward.cross(Vec3::UnitY());
        if (right.norm() < 1e-9) right = Vec3::UnitX();
        right.normalize();
        const Vec3 up = right.cross(forward);
        const double tv = std::tan(0.5 * kCameraAngle * kPi / 180.0) * kFitMargin;
        const double th = tv * viewAspect;
        double d = (eye - target).norm();
        for (const Vec3& c : corners) {
            const Vec3 rel = c - target;
            const double z = rel.dot(back);
            d = std::max({d, z + std::abs(rel.dot(right)) / th, z + std::abs(rel.dot(up)) / tv});
        }
        return target + d * back;
    }
};

}  // namespace

std::array<double, 3> graspStateColour(int state) {
    switch (static_cast<GraspState>(state)) {
        case GraspState::Free:
            return {0.62, 0.62, 0.65};
        case GraspState::Touched:
            return {0.98, 0.80, 0.18};
        case GraspState::Grasped:
            return {0.15, 0.75, 0.30};
        case GraspState::Bound:
            return {0.20, 0.45, 0.95};
        case GraspState::Released:
            return {0.90, 0.45, 0.15};
    }
    return {1.0, 0.0, 1.0};
}

Overlays Overlays::parse(const std::string& list) {
    Overlays o;
    std::stringstream in(list);
    std::string item;
    while (std::getline(in, item, ',')) {
        if (item.empty() || item == "none") continue;
        if (item == "all") {
            o.particles = o.bones = o.contacts = o.graspState = o.graspPair = true;
        } else if (item == "particles") {
            o.particles = true;
        } else if (item == "bones") {
            o.bones = true;
        } else if (item == "contacts") {
            o.contacts = true;
        } else if (item == "grasp") {
            o.graspState = true;
        } else if (item == "pair") {
            o.graspPair = true;
        } else {
            throw std::invalid_argument("unknown overlay '" + item +
                                        "' (particles, bones, contacts, grasp, pair, all, none)");
        }
    }
    return o;
}

std::string Overlays::names() const {
    std::string out;
    const auto add = [&](bool on, const char* name) {
        if (on) out += (out.empty() ? "" : ",") + std::string(name);
    };
    add(particles, "particles");
    add(bones, "bones");
    add(contacts, "contacts");
    add(graspState, "grasp");
    add(graspPair, "pair");
    return out.empty() ? "none" : out;
}

CameraPreset cameraPresetFromName(const std::string& name) {
    if (name == "trainee") return CameraPreset::Trainee;
    if (name == "overview") return CameraPreset::Overview;
    if (name == "closeup" || name == "close-up") return CameraPreset::CloseUp;
    throw std::invalid_argument("unknown camera '" + name + "' (trainee, overview, closeup)");
}

struct SceneView::Impl {
    Ptr<vtkRenderer> renderer = Ptr<vtkRenderer>::New();
    Ptr<vtkRenderWindow> offscreen;
    std::vector<PartActor> parts;
    std::vector<Ghost> ghosts;
    std::array<HandActor, 2> hands{};
    Ptr<vtkActor> bench;
    Ptr<vtkActor> floor;
    Lines particles{4.0, 1.0}, bones{1.0, 7.0}, contacts{6.0, 2.5}, pair{12.0, 3.5};
    Lines drop{7.0, 1.5};  // the palm's drop line to the bench, and its foot
    Overlays overlays;
    bool depthCues = true;
    bool benchShown = false;
    std::optional<Task> task;  // the task setScene was given
    CameraFit fit;
    vtkNew<vtkCallbackCommand> beforeRender;

    Impl() {
        renderer->GradientBackgroundOn();
        renderer->SetBackground(0.16, 0.18, 0.21);
        renderer->SetBackground2(0.42, 0.46, 0.52);
        // one light at the eye: the cheapest lighting VTK's shaders have (every further light,
        // or one from elsewhere, costs a software rasteriser a third more a frame)
        vtkNew<vtkLight> headlight;
        headlight->SetLightTypeToHeadlight();
        renderer->AddLight(headlight);
        renderer->SetTwoSidedLighting(true);
        renderer->UseFXAAOff();
        // the camera fits the view's shape at every render (a resized window included)
        beforeRender->SetClientData(this);
        beforeRender->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
            static_cast<Impl*>(self)->fitCamera();
        });
        renderer->AddObserver(vtkCommand::StartEvent, beforeRender);
    }

    void fitCamera() {
        if (!fit.active) return;
        vtkCamera* camera = renderer->GetActiveCamera();
        double p[3];
        camera->GetPosition(p);
        if ((Vec3(p[0], p[1], p[2]) - fit.placed).norm() > 1e-9) {
            fit.active = false;  // the user moved the camera: theirs now
            return;
        }
        const double aspect = renderer->GetTiledAspectRatio();
        if (!(aspect > 0.0) || aspect == fit.aspect) return;
        fit.aspect = aspect;
        fit.placed = fit.eyeFor(aspect);
        camera->SetPosition(fit.placed.x(), fit.placed.y(), fit.placed.z());
        renderer->ResetCameraClippingRange();
    }

    void clear() {
        renderer->RemoveAllViewProps();
        parts.clear();
        ghosts.clear();
        hands = {};
        bench = nullptr;
        floor = nullptr;
        fit = {};
        for (Lines* l : {&particles, &bones, &contacts, &pair, &drop}) {
            l->clear();
            l->done();
        }
    }

    /// Puts the ghosts last in the renderer's list (the opaque pass draws in that order).
    void ghostsLast() {
        for (Ghost& g : ghosts) {
            renderer->RemoveActor(g.actor);
            renderer->AddActor(g.actor);
        }
    }
};

SceneView::SceneView() : impl_(std::make_unique<Impl>()) {}
SceneView::~SceneView() = default;

vtkRenderer* SceneView::renderer() {
    return impl_->renderer;
}
const Overlays& SceneView::overlays() const {
    return impl_->overlays;
}

void SceneView::setScene(const SceneInstance& instance, const Task* task) {
    Impl& v = *impl_;
    v.clear();
    const SceneDescription& scene = instance.description();
    // an unlit box from `lo` to `hi` in one colour (the bench, the floor)
    const auto slab = [&](const Vec3& lo, const Vec3& hi, const std::array<double, 3>& colour) {
        vtkNew<vtkCubeSource> cube;
        cube->SetBounds(lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
        auto mapper = Ptr<vtkPolyDataMapper>::New();
        mapper->SetInputConnection(cube->GetOutputPort());
        auto actor = Ptr<vtkActor>::New();
        actor->SetMapper(mapper);
        actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
        actor->GetProperty()->LightingOff();
        v.renderer->AddActor(actor);
        return actor;
    };
    if (scene.bench) {
        const Vec3 half = 0.5 * scene.benchSize;
        v.bench = slab(Vec3(-half.x(), -scene.benchSize.y(), -half.z()),
                       Vec3(half.x(), 0.0, half.z()), kBench);
    }
    v.benchShown = scene.bench;
    // the room's floor, where a part that falls off comes to rest: drawn while one lies there
    // (a floor filling the view round the bench cost a quarter of the frame rate with software
    // rendering: render_bench)
    v.floor = slab(Vec3(-kFloorHalf, kRoomFloorHeight - 0.01, -kFloorHalf),
                   Vec3(kFloorHalf, kRoomFloorHeight, kFloorHalf), kFloor);
    v.floor->VisibilityOff();
    v.task = task ? std::optional<Task>(*task) : std::nullopt;
    std::map<const PartAsset*, Ptr<vtkPolyData>> polys;  // shared geometries, one poly each
    const auto polyFor = [&](const PartAsset& model) {
        auto& p = polys[&model];
        if (!p) p = polyOf(model.mesh);
        return p;
    };
    for (const ScenePart& part : instance.parts()) {
        PartActor a;
        a.sim = part.simId;
        a.id = part.id;
        a.colour = part.colour;
        a.fixture = part.fixture;
        a.actor = meshActor(polyFor(*part.asset), part.colour);
        setPose(a.actor, instance.simulation().physics().pose(part.simId));
        v.renderer->AddActor(a.actor);
        v.parts.push_back(a);
    }
    if (task) {
        for (std::size_t i = 0; i < task->steps.size(); ++i) {
            const TaskStep& step = task->steps[i];
            if (step.action != StepAction::Place) continue;
            const Target* target = scene.target(step.target);
            if (!target) continue;
            const ScenePart* part = nullptr;
            for (const ScenePart& p : instance.parts()) {
                if (p.id == step.part) part = &p;
            }
            if (!part) continue;
            Ghost g;
            g.step = i;
            g.actor = meshActor(polyFor(*part->asset), kGhost);
            g.actor->GetProperty()->SetOpacity(0.32);
            g.actor->GetProperty()->SetSpecular(0.0);
            g.actor->GetProperty()->BackfaceCullingOn();
            g.actor->ForceOpaqueOn();
            setPose(g.actor, target->pose);
            g.actor->PickableOff();
            v.ghosts.push_back(g);
        }
    }
    for (Lines* l : {&v.particles, &v.bones, &v.contacts, &v.pair, &v.drop}) {
        l->actor->SetVisibility(false);
        v.renderer->AddActor(l->actor);
    }
    v.ghostsLast();
    setCamera(CameraPreset::Trainee, instance, nullptr);
    update(instance, nullptr);
}

void SceneView::setOverlays(const Overlays& overlays) {
    impl_->overlays = overlays;
}

void SceneView::setDepthCues(bool on) {
    impl_->depthCues = on;
}

void SceneView::update(const SceneInstance& instance, const TaskRunner* runner) {
    Impl& v = *impl_;
    const Simulation& sim = instance.simulation();
    const Overlays& o = v.overlays;
    bool onFloor = false;
    for (PartActor& a : v.parts) {
        setPose(a.actor, sim.physics().pose(a.sim));
        onFloor = onFloor || sim.physics().onFloor(a.sim);
        std::array<double, 3> c = a.colour;
        const GraspState state = a.fixture ? GraspState::Free : sim.status(a.sim).state;
        if (o.graspState && !a.fixture) c = graspStateColour(static_cast<int>(state));
        a.actor->GetProperty()->SetColor(c[0], c[1], c[2]);
        // a part the hand touches or holds lights up a little: what is in contact, at a glance
        const bool touched =
            v.depthCues && state != GraspState::Free && state != GraspState::Released;
        a.actor->GetProperty()->SetAmbient(touched ? kAmbientTouched : kAmbient);
    }
    if (v.floor) v.floor->SetVisibility(onFloor ? 1 : 0);
    for (Ghost& g : v.ghosts) {
        const bool done =
            runner && g.step < runner->progress().size() && runner->progress()[g.step].done;
        const auto& c = done ? kGhostDone : kGhost;
        g.actor->GetProperty()->SetColor(c[0], c[1], c[2]);
        g.actor->GetProperty()->SetOpacity(done ? 0.45 : 0.32);
    }

    // the hands' skin
    bool added = false;  // an actor added: the ghosts go last again
    for (Side side : kSides) {
        const HandState& h = sim.hands().hand(side);
        HandActor& a = v.hands[static_cast<std::size_t>(side)];
        const bool show = h.active && h.model;
        if (show && a.model != h.model.get()) {
            if (a.actor) v.renderer->RemoveActor(a.actor);
            if (a.shadow) v.renderer->RemoveActor(a.shadow);
            a.shadow = nullptr;
            RenderMesh rest;
            rest.vertices = h.model->skin.restVertices;
            rest.triangles = h.model->skin.triangles;
            a.model = h.model.get();
            a.poly = polyOf(rest);
            a.points = a.poly->GetPoints();
            a.actor = meshActor(a.poly, kSkin, true);
            a.actor->GetProperty()->SetSpecular(0.1);
            a.actor->PickableOff();
            v.renderer->AddActor(a.actor);
            added = true;
        }
        if (show && !a.shadow && v.benchShown) {
            a.shadowPoints = Ptr<vtkPoints>::New();
            a.shadowPoints->DeepCopy(a.points);
            a.shadowPoly = Ptr<vtkPolyData>::New();
            a.shadowPoly->SetPoints(a.shadowPoints);
            a.shadowPoly->SetPolys(a.poly->GetPolys());
            auto mapper = Ptr<vtkPolyDataMapper>::New();
            mapper->SetInputData(a.shadowPoly);
            a.shadow = Ptr<vtkActor>::New();
            a.shadow->SetMapper(mapper);
            a.shadow->GetProperty()->SetColor(kShadow[0], kShadow[1], kShadow[2]);
            a.shadow->GetProperty()->LightingOff();
            a.shadow->PickableOff();
            v.renderer->AddActor(a.shadow);
            added = true;
        }
        if (a.shadow) a.shadow->SetVisibility(show && v.depthCues);
        if (!a.actor) continue;
        a.actor->SetVisibility(show);
        if (!show) continue;
        // see-through skin when what is under it is shown
        a.actor->GetProperty()->SetOpacity(
            o.particles || o.bones || o.contacts || o.graspPair ? 0.35 : 1.0);
        const std::vector<Vec3>& skin = sim.hands().skin(side);  // every vertex, once a frame
        const auto n = static_cast<vtkIdType>(std::min<std::size_t>(
            skin.size(), static_cast<std::size_t>(a.points->GetNumberOfPoints())));
        for (vtkIdType i = 0; i < n; ++i) {
            const Vec3& p = skin[static_cast<std::size_t>(i)];
            a.points->SetPoint(i, p.x(), p.y(), p.z());
        }
        a.points->Modified();
        a.poly->Modified();
        if (a.shadow && v.depthCues) {
            // straight down (the light overhead), on the bench top: where the hand is over
            for (vtkIdType i = 0; i < n; ++i) {
                const Vec3& p = skin[static_cast<std::size_t>(i)];
                a.shadowPoints->SetPoint(i, p.x(), kShadowLift, p.z());
            }
            a.shadowPoints->Modified();
            a.shadowPoly->Modified();
        }
    }

    if (added) v.ghostsLast();

    // overlays
    v.particles.clear();
    v.bones.clear();
    v.contacts.clear();
    v.pair.clear();
    v.drop.clear();
    for (Side side : kSides) {
        const HandState& h = sim.hands().hand(side);
        if (!h.active || !h.model) continue;
        if (v.depthCues && v.benchShown) {
            // the palm's drop line: how high above the bench, and over which point of it
            const Vec3 palm = h.contactPose.bones[kPalmBone].position;
            if (palm.y() > kShadowLift) {
                const Vec3 foot(palm.x(), kShadowLift, palm.z());
                v.drop.line(palm, foot, {250, 250, 235});
                v.drop.point(foot, {250, 250, 235});
            }
        }
        if (o.particles) {
            for (const Vec3& p : h.particles.position)
                v.particles.point(p, {40, 200, 255});
        }
        if (o.bones) {
            for (int b = 0; b < kBoneCount; ++b) {
                if (!isCapsuleBone(b)) continue;
                const Pose& pose = h.contactPose.bones[static_cast<std::size_t>(b)];
                const double len = h.model->boneShapes[static_cast<std::size_t>(b)].length;
                const Vec3 end = pose.position + pose.rotation * Vec3(0.0, 0.0, len);
                v.bones.line(pose.position, end, {255, 255, 255});
            }
        }
    }
    if (o.contacts) {
        for (const Contact& c : sim.contacts()) {
            v.contacts.point(c.point, {255, 60, 40});
            v.contacts.line(c.point, c.point + 0.008 * c.normal, {255, 150, 40});
        }
    }
    if (o.graspPair) {
        for (const PartActor& a : v.parts) {
            const auto& opp = sim.status(a.sim).opposition;
            if (!opp) continue;
            v.pair.point(opp->pointA, {255, 0, 220});
            v.pair.point(opp->pointB, {255, 0, 220});
            v.pair.line(opp->pointA, opp->pointB, {255, 120, 240});
            v.pair.line(opp->pointA, opp->pointA + 0.015 * opp->normalA, {255, 255, 0});
            v.pair.line(opp->pointB, opp->pointB + 0.015 * opp->normalB, {255, 255, 0});
        }
    }
    v.particles.actor->SetVisibility(o.particles);
    v.bones.actor->SetVisibility(o.bones);
    v.contacts.actor->SetVisibility(o.contacts);
    v.pair.actor->SetVisibility(o.graspPair);
    v.drop.actor->SetVisibility(v.depthCues && v.benchShown);
    for (Lines* l : {&v.particles, &v.bones, &v.contacts, &v.pair, &v.drop})
        l->done();
}

void SceneView::setCamera(CameraPreset preset, const SceneInstance& instance,
                          const TaskRunner* runner) {
    const SceneDescription& scene = instance.description();
    Vec3 eye = scene.camera.eye, target = scene.camera.target;
    const Vec3 back = (eye - target).normalized();
    if (preset == CameraPreset::Overview) {
        eye = target + 1.9 * (eye - target) + Vec3(0.0, 0.35, 0.0);
    } else if (preset == CameraPreset::CloseUp) {
        Vec3 focus = target;
        if (runner && runner->currentStep() >= 0) {
            const TaskStep& step =
                runner->task().steps[static_cast<std::size_t>(runner->currentStep())];
            for (const ScenePart& p : instance.parts()) {
                if (p.id == step.part)
                    focus = instance.simulation().physics().pose(p.simId).position;
            }
        }
        target = focus;
        eye = focus + 0.28 * back;
    }
    CameraFit& fit = impl_->fit;
    fit = {};
    if (preset != CameraPreset::CloseUp) {
        // the work area: the task's parts where they lie now and its targets (every movable
        // part when there is no task), each as its bounding box
        const Task* task = runner ? &runner->task() : (impl_->task ? &*impl_->task : nullptr);
        const auto add = [&](const PartAsset& asset, const Pose& pose) {
            const Eigen::AlignedBox3d b = asset.mesh.bounds();
            const Transform t = pose.toTransform();
            for (int k = 0; k < 8; ++k)
                fit.corners.push_back(t *
                                      b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
        };
        for (const ScenePart& p : instance.parts()) {
            if (p.fixture) continue;
            bool inTask = !task;
            for (std::size_t i = 0; task && i < task->steps.size(); ++i)
                inTask = inTask || task->steps[i].part == p.id;
            if (!inTask) continue;
            add(*p.asset, instance.simulation().physics().pose(p.simId));
            for (std::size_t i = 0; task && i < task->steps.size(); ++i) {
                if (task->steps[i].part != p.id || task->steps[i].action != StepAction::Place)
                    continue;
                if (const Target* t = scene.target(task->steps[i].target)) add(*p.asset, t->pose);
            }
        }
        fit.active = !fit.corners.empty();
        fit.eye = eye;
        fit.target = target;
        fit.placed = eye;
    }
    vtkCamera* camera = impl_->renderer->GetActiveCamera();
    camera->SetPosition(eye.x(), eye.y(), eye.z());
    camera->SetFocalPoint(target.x(), target.y(), target.z());
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(kCameraAngle);
    impl_->renderer->ResetCameraClippingRange();
}

void SceneView::renderOffscreen(int width, int height) {
    Impl& v = *impl_;
    if (!v.offscreen) {
        v.offscreen = Ptr<vtkRenderWindow>::New();
        v.offscreen->SetOffScreenRendering(1);
        v.offscreen->SetMultiSamples(0);
        v.offscreen->AddRenderer(v.renderer);
    }
    v.offscreen->SetSize(width, height);
    v.renderer->ResetCameraClippingRange();
    v.offscreen->Render();
}

void SceneView::renderToPng(const std::string& file, int width, int height) {
    renderOffscreen(width, height);
    writeWindowPng(impl_->offscreen, file, "render");
}

bool SceneView::floorShown() const {
    return impl_->floor && impl_->floor->GetVisibility() != 0;
}

int SceneView::visibleActors() const {
    int n = 0;
    vtkActorCollection* actors = impl_->renderer->GetActors();
    actors->InitTraversal();
    while (vtkActor* a = actors->GetNextActor()) {
        if (a->GetVisibility()) ++n;
    }
    return n;
}

}  // namespace handson::view
