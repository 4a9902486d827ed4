#include <handson/devices/DesktopHand.h>
#include <handson/devices/LeapServiceTracker.h>
#include <handson/devices/OpenXrTracker.h>
#include <handson/devices/PlaybackTracker.h>
#include <handson/devices/Sources.h>

#include <stdexcept>

namespace handson {

const std::vector<std::string>& sourceKinds() {
    static const std::vector<std::string> kinds = {"leap", "openxr", "desktop", "playback"};
    return kinds;
}

std::unique_ptr<Tracker> makeTracker(const SourceChoice& choice) {
    if (choice.kind == "leap") {
        LeapServiceOptions o;
        o.url = choice.url;
        if (choice.mount == "headset") {
            // a head at standing height over the bench's front edge, looking forward
            o.mount = MountTransform::leapOnHeadset(Transform(Eigen::Translation3d(0, 0.45, 0.35)));
            o.mountName = "leap-on-headset";
            o.optimizeHmd = true;
        } else if (choice.mount != "desk") {
            throw std::invalid_argument("the Leap mount must be desk or headset, not '" +
                                        choice.mount + "'");
        }
        return std::make_unique<LeapServiceTracker>(o);
    }
    if (choice.kind == "openxr") return std::make_unique<OpenXrTracker>();
    if (choice.kind == "desktop") return std::make_unique<DesktopHandTracker>();
    if (choice.kind == "playback") {
        if (choice.recording.empty()) throw std::invalid_argument("playback needs a recording");
        return PlaybackTracker::open(choice.recording);
    }
    throw std::invalid_argument("unknown source '" + choice.kind +
                                "' (leap, openxr, desktop or playback)");
}

}  // namespace handson
