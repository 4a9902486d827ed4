#pragma once
// The workstation's menu bar: File, Scene, Trial, View (cameras, overlays, panels), Language
// and Help, with their shortcuts and their words in the language chosen. The window gives what
// each action does; this builds and names them.

#include <handson/view/SceneView.h>

#include <QObject>
#include <QString>

#include <array>
#include <functional>
#include <map>
#include <vector>

class QAction;
class QDockWidget;
class QMenu;
class QMenuBar;

namespace handson::gui {

struct MenuHandlers {
    std::function<void()> openScene, importPart, openGrasp, database, lrs, exportRecords, quit;
    std::function<void(const QString&)> loadScene, language;
    std::function<void()> start, stop, resetParts;
    std::function<void(int)> camera;
    std::function<void()> overlaysChanged;
    std::function<void()> help, about;
};

class MainMenus : public QObject {
    Q_OBJECT
  public:
    MainMenus(QMenuBar* bar, const std::vector<QDockWidget*>& docks, MenuHandlers handlers,
              QObject* parent);
    void retranslate();
    view::Overlays overlays() const;
    void setOverlays(const view::Overlays& o);
    /// Export is for a signed-in trainer only.
    void setExportEnabled(bool on);

  private:
    MenuHandlers h_;
    QMenu *file_ = nullptr, *scene_ = nullptr, *trial_ = nullptr, *view_ = nullptr,
          *overlay_ = nullptr, *language_ = nullptr, *help_ = nullptr;
    std::map<QString, QAction*> actions_;  ///< by their role: "open", "import", ...
    std::array<QAction*, 3> cameras_{};
    std::array<QAction*, 5> overlays_{};
};

}  // namespace handson::gui
