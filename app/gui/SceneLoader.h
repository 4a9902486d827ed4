#pragma once
// Loads a scene off the window's thread: the description read (a built-in scene, a file, or the
// current scene with an imported part added), its task chosen, and one run built so that its
// parts and imported meshes are in the asset cache when the window's controller builds its own.

#include <handson/scenes/Scene.h>
#include <handson/trial/TrialRun.h>

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <string>

namespace handson::gui {

struct LoadedScene {
    SceneDescription scene;
    std::string task;
    std::unique_ptr<TrialRun> warm;  ///< built in the background: its part assets stay cached
    QString error;                   ///< why it could not be loaded; empty when it was
};

/// What SceneLoader::start() loads to add the mesh or scan at `path` (`unit` metres a file unit)
/// to `scene` as a part of its own: read in the background, standing on the bench in front of
/// the trainee. Throws SceneError for a file that is not a mesh.
std::function<SceneDescription()> withImportedPart(SceneDescription scene, const std::string& path,
                                                   double unit);

class SceneLoader : public QObject {
    Q_OBJECT
  public:
    explicit SceneLoader(QObject* parent = nullptr);
    ~SceneLoader() override;

    /// Starts loading what `make` gives, with `task` (the scene's first task when empty or
    /// unknown). False when a load is still running.
    bool start(std::function<SceneDescription()> make, const std::string& task);
    bool busy() const { return watcher_.isRunning(); }

  signals:
    void loaded(std::shared_ptr<LoadedScene> result);

  private:
    QFutureWatcher<std::shared_ptr<LoadedScene>> watcher_;
};

}  // namespace handson::gui
