#include "SceneLoader.h"

#include <handson/scenes/SceneInstance.h>

#include <QtConcurrent>

#include <filesystem>
#include <stdexcept>

namespace handson::gui {

std::function<SceneDescription()> withImportedPart(SceneDescription scene, const std::string& path,
                                                   double unit) {
    const std::string stem = std::filesystem::path(path).stem().string();
    // holds the imported asset until the background run has it (the asset cache is weak)
    auto keep = std::make_shared<std::shared_ptr<const PartAsset>>();
    return [scene, path, unit, stem, keep]() mutable {
        SceneObject part;
        int n = 1;
        while (scene.part("imported-" + std::to_string(n)))
            ++n;
        part.id = "imported-" + std::to_string(n);
        part.name = stem;
        part.geometry.type = "mesh";
        part.geometry.meshFile = path;
        part.geometry.meshUnit = unit;
        part.density = 1200.0;  // a plastic print, until the user says otherwise
        part.colour = {0.85, 0.55, 0.2};
        // the mesh is read here (the slow part), then stands on the bench in front
        *keep = partAsset(part.geometry);
        const auto bounds = (*keep)->mesh.bounds();
        part.pose.position = Vec3(0.0, 0.5 * (bounds.max().y() - bounds.min().y()) + 0.002, 0.2);
        scene.parts.push_back(part);
        return scene;
    };
}

SceneLoader::SceneLoader(QObject* parent) : QObject(parent) {
    connect(&watcher_, &QFutureWatcher<std::shared_ptr<LoadedScene>>::finished, this,
            [this] { emit loaded(watcher_.result()); });
}

SceneLoader::~SceneLoader() {
    watcher_.waitForFinished();
}

bool SceneLoader::start(std::function<SceneDescription()> make, const std::string& task) {
    if (watcher_.isRunning()) return false;
    watcher_.setFuture(QtConcurrent::run([make = std::move(make), task]() {
        auto out = std::make_shared<LoadedScene>();
        try {
            out->scene = make();
            if (out->scene.tasks.empty())
                throw std::invalid_argument(out->scene.file + ": the scene has no task to run");
            out->task = !task.empty() && out->scene.task(task) ? task : out->scene.tasks.front().id;
            // parts and imported meshes are built here, off the window's thread
            out->warm =
                std::make_unique<TrialRun>(out->scene, out->task, InteractionMethod::Ours, "");
        } catch (const std::exception& e) {
            out->error = QString::fromStdString(e.what());
        }
        return out;
    }));
    return true;
}

}  // namespace handson::gui
