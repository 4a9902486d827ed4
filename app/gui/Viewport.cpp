#include "Viewport.h"

#include "TrialController.h"

#include <handson/devices/DesktopHand.h>
#include <handson/view/SceneView.h>

#include <QVTKOpenGLNativeWidget.h>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include <optional>

namespace handson::gui {
namespace {

std::optional<DesktopKey> desktopKey(int key) {
    switch (key) {
        case Qt::Key_A:
        case Qt::Key_Left:
            return DesktopKey::Left;
        case Qt::Key_D:
        case Qt::Key_Right:
            return DesktopKey::Right;
        case Qt::Key_W:
        case Qt::Key_Up:
            return DesktopKey::Up;
        case Qt::Key_S:
        case Qt::Key_Down:
            return DesktopKey::Down;
        case Qt::Key_PageUp:
            return DesktopKey::Farther;
        case Qt::Key_PageDown:
            return DesktopKey::Closer;
        case Qt::Key_Q:
            return DesktopKey::YawLeft;
        case Qt::Key_E:
            return DesktopKey::YawRight;
        case Qt::Key_R:
            return DesktopKey::PitchUp;
        case Qt::Key_F:
            return DesktopKey::PitchDown;
        case Qt::Key_Z:
            return DesktopKey::RollLeft;
        case Qt::Key_C:
            return DesktopKey::RollRight;
        case Qt::Key_Space:
            return DesktopKey::Grip;
        case Qt::Key_Shift:
            return DesktopKey::Pinch;
        case Qt::Key_G:
            return DesktopKey::LockGrip;
        case Qt::Key_H:
            return DesktopKey::SwitchHand;
        case Qt::Key_Backspace:
            return DesktopKey::Reset;
        default:
            return std::nullopt;
    }
}

}  // namespace

Viewport::Viewport(TrialController& controller, QObject* parent)
    : QObject(parent), controller_(controller), view_(std::make_unique<view::SceneView>()) {
    widget_ = new QVTKOpenGLNativeWidget;
    widget_->setObjectName("sceneView");
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    widget_->setRenderWindow(window);
    window->AddRenderer(view_->renderer());
    widget_->setFocusPolicy(Qt::StrongFocus);
    widget_->setMouseTracking(true);
    widget_->installEventFilter(this);
    widget_->setMinimumSize(480, 320);
    connect(&controller_, &TrialController::advanced, this, [this] { dirty_ = true; });
    connect(&timer_, &QTimer::timeout, this, [this] {
        render();
        emit ticked();
    });
    timer_.start(16);
}

Viewport::~Viewport() {
    timer_.stop();
}

QWidget* Viewport::widget() {
    return widget_;
}

void Viewport::focus() {
    widget_->setFocus();
}

void Viewport::setCamera(int preset) {
    camera_ = preset;
    if (!controller_.run()) return;
    view_->setCamera(static_cast<view::CameraPreset>(preset), controller_.run()->instance(),
                     &controller_.run()->runner());
    dirty_ = true;
}

void Viewport::setOverlays(const view::Overlays& overlays) {
    view_->setOverlays(overlays);
    dirty_ = true;
}

void Viewport::render() {
    if (!clock_.isValid()) clock_.start();
    const TrialRun* run = controller_.run();
    if (!run || loading_) return;
    if (controller_.runGeneration() != shownGeneration_) {
        // a fresh run (a new trial, scene, task or method): the same parts, new bodies
        view_->setScene(run->instance(), controller_.scene().task(controller_.task()));
        if (camera_ != 0) setCamera(camera_);
        shownGeneration_ = controller_.runGeneration();
        dirty_ = true;
    }
    if (!dirty_) return;
    dirty_ = false;
    view_->update(run->instance(), &run->runner());
    widget_->renderWindow()->Render();
    ++frames_;
    if (clock_.elapsed() >= 1000) {
        renderRate_ = static_cast<double>(frames_) * 1000.0 / static_cast<double>(clock_.elapsed());
        frames_ = 0;
        clock_.restart();
    }
}

bool Viewport::eventFilter(QObject* watched, QEvent* event) {
    DesktopHandTracker* hand = controller_.desktopHand();
    if (watched != widget_ || !hand) return QObject::eventFilter(watched, event);
    switch (event->type()) {
        case QEvent::KeyPress:
        case QEvent::KeyRelease: {
            auto* e = static_cast<QKeyEvent*>(event);
            if (e->modifiers() & (Qt::ControlModifier | Qt::AltModifier)) break;
            const auto key = desktopKey(e->key());
            if (!key) break;
            if (!e->isAutoRepeat()) hand->setKey(*key, event->type() == QEvent::KeyPress);
            return true;
        }
        case QEvent::MouseMove: {
            auto* e = static_cast<QMouseEvent*>(event);
            const QPoint d = e->pos() - lastMouse_;
            lastMouse_ = e->pos();
            if ((e->modifiers() & Qt::AltModifier) || (e->buttons() & Qt::MiddleButton)) break;
            hand->mouseMove(d.x(), -d.y());
            return true;
        }
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonRelease: {
            auto* e = static_cast<QMouseEvent*>(event);
            lastMouse_ = e->pos();
            if ((e->modifiers() & Qt::AltModifier) || e->button() == Qt::MiddleButton) break;
            const bool down = event->type() == QEvent::MouseButtonPress;
            if (e->button() == Qt::LeftButton) hand->setKey(DesktopKey::Grip, down);
            if (e->button() == Qt::RightButton) hand->setKey(DesktopKey::Pinch, down);
            widget_->setFocus();
            return true;
        }
        case QEvent::Wheel: {
            auto* e = static_cast<QWheelEvent*>(event);
            if (e->modifiers() & Qt::AltModifier) break;
            hand->wheel(e->angleDelta().y() / 120.0);
            return true;
        }
        default:
            break;
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace handson::gui
