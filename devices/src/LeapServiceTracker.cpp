#include <handson/core/PrintableText.h>
#include <handson/devices/LeapJson.h>
#include <handson/devices/LeapServiceTracker.h>

#include <QCoreApplication>
#include <QTimer>
#include <QUrl>
#include <QWebSocket>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace handson {

struct LeapServiceTracker::Impl {
    LeapServiceTracker& owner;
    QWebSocket socket;
    QTimer retry;
    bool running = false;
    bool everConnected = false;
    bool connectedNow = false;  ///< the current attempt got through
    double backoff = 0.25;
    // timebase: tracker time = baseTime + (timestamp - baseUs) * 1e-6
    std::optional<std::int64_t> baseUs;
    double baseTime = 0.0;
    std::int64_t lastUs = 0;
    bool rebaseOnNextFrame = false;
    std::string serviceVersion;

    explicit Impl(LeapServiceTracker& o) : owner(o) {
        retry.setSingleShot(true);
        QObject::connect(&retry, &QTimer::timeout, &socket, [this] { open(); });
        QObject::connect(&socket, &QWebSocket::connected, &socket, [this] { onConnected(); });
        QObject::connect(&socket, &QWebSocket::disconnected, &socket, [this] { onDisconnected(); });
        QObject::connect(&socket, &QWebSocket::textMessageReceived, &socket,
                         [this](const QString& m) { onText(m.toStdString()); });
        QObject::connect(&socket, &QWebSocket::binaryMessageReceived, &socket,
                         [this](const QByteArray&) { owner.reject("binary_message"); });
    }

    void open() {
        if (!running) return;
        connectedNow = false;
        owner.setState(TrackerState::Connecting, "connecting to " + owner.options_.url);
        socket.open(QUrl(QString::fromStdString(owner.options_.url)));
    }

    void onConnected() {
        if (everConnected) {
            owner.countReconnect();
            rebaseOnNextFrame = true;
        }
        everConnected = true;
        connectedNow = true;
        backoff = owner.options_.firstRetrySeconds;
        owner.setState(TrackerState::Searching,
                       "connected to " + owner.options_.url + ", waiting for frames");
        if (owner.options_.background) socket.sendTextMessage(R"({"background":true})");
        socket.sendTextMessage(R"({"focused":true})");
        if (owner.options_.optimizeHmd) socket.sendTextMessage(R"({"optimizeHMD":true})");
    }

    void onDisconnected() {
        if (!running) return;
        // the close reason is the peer's text: shown escaped and short
        const std::string why = socket.closeReason().isEmpty()
                                    ? socket.errorString().toStdString()
                                    : quotedPrintable(socket.closeReason().toStdString());
        char retryText[64];
        std::snprintf(retryText, sizeof retryText, "; retrying in %.2f s", backoff);
        const std::string what = connectedNow
                                     ? "the Leap service at " + owner.options_.url + " went away: "
                                     : "no Leap service at " + owner.options_.url + ": ";
        connectedNow = false;
        owner.setState(TrackerState::Disconnected, what + why + retryText);
        retry.start(static_cast<int>(std::lround(backoff * 1000.0)));
        backoff = std::min(backoff * 2.0, owner.options_.maxRetrySeconds);
    }

    void onControlMessage(const std::string& text) {
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(text);
        } catch (const nlohmann::json::exception&) {
            owner.reject("not_a_frame");
            return;
        }
        if (j.is_object() && j.contains("version") && !j.contains("hands")) {
            const auto& v = j["version"];
            if (!v.is_number() || v.get<double>() != 6.0) {
                owner.reject("unsupported_protocol_version");
                return;
            }
            serviceVersion = j.contains("serviceVersion") && j["serviceVersion"].is_string()
                                 ? j["serviceVersion"].get<std::string>()
                                 : std::string();
            owner.setDevice(serviceVersion.empty()
                                ? "Leap Motion service (protocol v6)"
                                : "Leap Motion service " + printable(serviceVersion, 40));
            return;
        }
        if (j.is_object() && j.contains("event") && j["event"].is_object()) {
            const auto& e = j["event"];
            if (e.contains("state") && e["state"].is_object()) {
                const auto& s = e["state"];
                const bool attached = s.contains("attached") && s["attached"].is_boolean() &&
                                      s["attached"].get<bool>();
                const bool streaming = s.contains("streaming") && s["streaming"].is_boolean() &&
                                       s["streaming"].get<bool>();
                if (!attached) {
                    owner.setState(TrackerState::Searching,
                                   "the Leap service has no device attached");
                } else if (!streaming) {
                    owner.setState(TrackerState::Searching, "the Leap device is not streaming");
                }
            }
            return;
        }
        owner.reject("not_a_frame");
    }

    void onText(const std::string& text) {
        const LeapParseResult parsed = parseLeapFrame(text);
        if (!parsed.frame) {
            if (parsed.reason == RejectReason::NotAFrame) {
                onControlMessage(text);
            } else {
                owner.reject(std::string(reasonName(parsed.reason)));
            }
            return;
        }
        const std::int64_t ts = parsed.frame->timestampUs;
        if (!baseUs) {
            baseUs = ts;
            lastUs = ts;
        } else if (rebaseOnNextFrame && ts <= lastUs) {
            // the service restarted and its clock with it: continue the timeline at the real
            // time now, so the outage stays visible (in the recording, as a pause)
            baseTime = owner.trackerTimeNow();
            baseUs = ts;
        }
        // frames out of order and clocks that jump are the timestamp guard's (deliver())
        rebaseOnNextFrame = false;
        const double t = baseTime + static_cast<double>(ts - *baseUs) * 1e-6;
        const MappedFrame mapped = mapLeapFrame(*parsed.frame, owner.options_.mount, t);
        for (const HandRejection& r : mapped.rejectedHands)
            owner.reject(std::string(reasonName(r.reason)));
        if (owner.deliver(mapped.frame)) lastUs = ts;
    }
};

LeapServiceTracker::LeapServiceTracker(LeapServiceOptions options, Clock clock)
    : TrackerBase(options.holdSeconds, std::move(clock)), options_(std::move(options)) {}

LeapServiceTracker::~LeapServiceTracker() {
    stop();
}

void LeapServiceTracker::start() {
    if (impl_ && impl_->running) return;
    if (!QCoreApplication::instance()) {
        setState(TrackerState::Error,
                 "the Leap tracker needs a running Qt application (QCoreApplication)");
        return;
    }
    const QUrl url(QString::fromStdString(options_.url));
    if (!url.isValid() || (url.scheme() != "ws" && url.scheme() != "wss") || url.host().isEmpty()) {
        setState(TrackerState::Error,
                 "not a WebSocket URL: '" + options_.url + "' (expected ws://HOST:PORT/v6.json)");
        return;
    }
    impl_ = std::make_unique<Impl>(*this);
    impl_->running = true;
    impl_->backoff = options_.firstRetrySeconds;
    impl_->open();
}

void LeapServiceTracker::stop() {
    if (!impl_) return;
    impl_->running = false;
    impl_->retry.stop();
    impl_->socket.abort();
    impl_.reset();
    setState(TrackerState::Stopped);
}

RecordingHeader LeapServiceTracker::recordingHeader() const {
    RecordingHeader h;
    h.source = "leap";
    const TrackerStatus s = status();
    h.device = s.device.empty() ? "Leap Motion service at " + options_.url : s.device;
    h.frameRate = s.frameRate;
    h.mount = options_.mountName;
    h.mountTransform = options_.mount;
    return h;
}

}  // namespace handson
