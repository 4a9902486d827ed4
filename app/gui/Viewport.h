#pragma once
// The viewport controller: the 3-D view in the window's middle (a QVTKOpenGLNativeWidget
// showing a view::SceneView of the controller's run), rendered on its own timer only when the
// run advanced; its camera preset and overlays; and the desktop hand's mouse and keys, which it
// passes to the tracker while the view has the focus.

#include <QElapsedTimer>
#include <QObject>
#include <QPoint>
#include <QTimer>

#include <memory>

class QVTKOpenGLNativeWidget;
class QWidget;

namespace handson::view {
class SceneView;
struct Overlays;
}  // namespace handson::view

namespace handson::gui {

class TrialController;

class Viewport : public QObject {
    Q_OBJECT
  public:
    explicit Viewport(TrialController& controller, QObject* parent = nullptr);
    ~Viewport() override;

    QWidget* widget();  ///< object name "sceneView"
    view::SceneView& view() { return *view_; }
    /// 0 trainee, 1 overview, 2 close-up (view::CameraPreset).
    void setCamera(int preset);
    int camera() const { return camera_; }
    void setOverlays(const view::Overlays& overlays);
    /// While a scene loads nothing is drawn.
    void setLoading(bool loading) { loading_ = loading; }
    void markDirty() { dirty_ = true; }
    void focus();
    /// Rendered frames a second over the last second.
    double renderRate() const { return renderRate_; }

  signals:
    /// After every tick of the render timer (drawn or not).
    void ticked();

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void render();

    TrialController& controller_;
    std::unique_ptr<view::SceneView> view_;
    QVTKOpenGLNativeWidget* widget_ = nullptr;
    QTimer timer_;
    QElapsedTimer clock_;
    long frames_ = 0;
    double renderRate_ = 0.0;
    long shownGeneration_ = -1;  ///< the controller's run the view shows
    int camera_ = 0;
    bool dirty_ = true;
    bool loading_ = false;
    QPoint lastMouse_;
};

}  // namespace handson::gui
