#include <handson/core/OpenXrHand.h>
#include <handson/devices/OpenXrTracker.h>

#include <time.h>

#define XR_USE_TIMESPEC
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <chrono>
#include <thread>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace handson {
namespace {

std::string resultName(XrInstance instance, XrResult r) {
    char text[XR_MAX_RESULT_STRING_SIZE] = {};
    if (instance != XR_NULL_HANDLE && xrResultToString(instance, r, text) == XR_SUCCESS) {
        return text;
    }
    switch (r) {
        case XR_ERROR_RUNTIME_UNAVAILABLE:
            return "XR_ERROR_RUNTIME_UNAVAILABLE";
        case XR_ERROR_RUNTIME_FAILURE:
            return "XR_ERROR_RUNTIME_FAILURE";
        case XR_ERROR_INSTANCE_LOST:
            return "XR_ERROR_INSTANCE_LOST";
        case XR_ERROR_EXTENSION_NOT_PRESENT:
            return "XR_ERROR_EXTENSION_NOT_PRESENT";
        case XR_ERROR_FORM_FACTOR_UNAVAILABLE:
            return "XR_ERROR_FORM_FACTOR_UNAVAILABLE";
        default:
            return "XrResult " + std::to_string(static_cast<int>(r));
    }
}

const char* kNoRuntime =
    "no OpenXR runtime: the OpenXR loader found no active runtime (install one, e.g. Monado or "
    "SteamVR, and make it active: /etc/xdg/openxr/1/active_runtime.json, "
    "~/.config/openxr/1/active_runtime.json, or XR_RUNTIME_JSON; XR_LOADER_DEBUG=error shows "
    "the loader's own messages)";

std::vector<std::string> runtimeExtensions(XrResult* result) {
    // the loader prints its errors to stderr unless told otherwise; HandsOn reports them itself
    ::setenv("XR_LOADER_DEBUG", "none", 0);
    std::uint32_t count = 0;
    *result = xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr);
    if (XR_FAILED(*result)) return {};
    std::vector<XrExtensionProperties> props(count, {XR_TYPE_EXTENSION_PROPERTIES, nullptr, {}, 0});
    *result = xrEnumerateInstanceExtensionProperties(nullptr, count, &count, props.data());
    std::vector<std::string> names;
    for (const auto& p : props)
        names.emplace_back(p.extensionName);
    return names;
}

bool has(const std::vector<std::string>& names, const char* name) {
    for (const auto& n : names)
        if (n == name) return true;
    return false;
}

Pose poseOf(const XrPosef& p) {
    Pose out;
    out.position = Vec3(p.position.x, p.position.y, p.position.z);
    out.rotation = Quat(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
    return out;
}

}  // namespace

struct OpenXrTracker::Session {
    XrInstance instance = XR_NULL_HANDLE;
    XrSystemId system = XR_NULL_SYSTEM_ID;
    XrSession session = XR_NULL_HANDLE;
    XrSpace space = XR_NULL_HANDLE;
    bool handTracking = false;
    std::array<XrHandTrackerEXT, 2> hands{XR_NULL_HANDLE, XR_NULL_HANDLE};
    PFN_xrCreateHandTrackerEXT createHandTracker = nullptr;
    PFN_xrDestroyHandTrackerEXT destroyHandTracker = nullptr;
    PFN_xrLocateHandJointsEXT locateHandJoints = nullptr;
    XrActionSet actionSet = XR_NULL_HANDLE;
    XrAction poseAction = XR_NULL_HANDLE, triggerAction = XR_NULL_HANDLE,
             gripAction = XR_NULL_HANDLE;
    std::array<XrPath, 2> handPaths{XR_NULL_PATH, XR_NULL_PATH};
    std::array<XrSpace, 2> controllerSpaces{XR_NULL_HANDLE, XR_NULL_HANDLE};
    bool running = false;
    std::string runtimeName;
    std::optional<XrTime> firstTime;
    XrTime lastTime = 0;
    bool frameCalls = true;  ///< xrBeginFrame/xrEndFrame (a headless session may refuse them)
    PFN_xrConvertTimespecTimeToTimeKHR convertTime = nullptr;
    std::string profiles;  ///< the interaction profiles the runtime took our bindings for
    // the hands and wands of the last frame, and when they last changed (a tracking source that
    // stopped leaves the runtime repeating its last state)
    std::optional<HandFrame> previous;
    ControllerFrame previousControllers;
    std::chrono::steady_clock::time_point changedAt = std::chrono::steady_clock::now();
    bool frozen = false;

    /// The runtime's time now (0 without XR_KHR_convert_timespec_time).
    XrTime now() const {
        if (!convertTime) return 0;
        timespec ts{};
        ::clock_gettime(CLOCK_MONOTONIC, &ts);
        XrTime t = 0;
        return XR_SUCCEEDED(convertTime(instance, &ts, &t)) ? t : 0;
    }

    ~Session() {
        for (XrSpace s : controllerSpaces)
            if (s != XR_NULL_HANDLE) xrDestroySpace(s);
        for (XrHandTrackerEXT h : hands)
            if (h != XR_NULL_HANDLE && destroyHandTracker) destroyHandTracker(h);
        if (space != XR_NULL_HANDLE) xrDestroySpace(space);
        if (actionSet != XR_NULL_HANDLE) xrDestroyActionSet(actionSet);
        if (session != XR_NULL_HANDLE) xrDestroySession(session);
        if (instance != XR_NULL_HANDLE) xrDestroyInstance(instance);
    }

    // Sets up everything; returns an error message or "".
    std::string open(const OpenXrOptions& options) {
        XrResult r = XR_SUCCESS;
        const auto extensions = runtimeExtensions(&r);
        if (r == XR_ERROR_RUNTIME_UNAVAILABLE || r == XR_ERROR_RUNTIME_FAILURE) return kNoRuntime;
        if (XR_FAILED(r)) return "the OpenXR loader failed: " + resultName(XR_NULL_HANDLE, r);
        std::vector<const char*> enable;
        const bool headless = has(extensions, XR_MND_HEADLESS_EXTENSION_NAME);
        handTracking = options.handTracking && has(extensions, XR_EXT_HAND_TRACKING_EXTENSION_NAME);
        if (headless) enable.push_back(XR_MND_HEADLESS_EXTENSION_NAME);
        if (handTracking) enable.push_back(XR_EXT_HAND_TRACKING_EXTENSION_NAME);
        const bool timespec = has(extensions, XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME);
        if (timespec) enable.push_back(XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME);
        if (!handTracking && !options.controllers) {
            return "the OpenXR runtime does not offer XR_EXT_hand_tracking, and controllers are "
                   "switched off";
        }

        XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
        std::strncpy(info.applicationInfo.applicationName, "HandsOn",
                     XR_MAX_APPLICATION_NAME_SIZE - 1);
        info.applicationInfo.applicationVersion = 1;
        std::strncpy(info.applicationInfo.engineName, "HandsOn", XR_MAX_ENGINE_NAME_SIZE - 1);
        info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
        info.enabledExtensionCount = static_cast<std::uint32_t>(enable.size());
        info.enabledExtensionNames = enable.data();
        r = xrCreateInstance(&info, &instance);
        if (r == XR_ERROR_RUNTIME_UNAVAILABLE || r == XR_ERROR_RUNTIME_FAILURE) return kNoRuntime;
        if (XR_FAILED(r))
            return "cannot create an OpenXR instance: " + resultName(XR_NULL_HANDLE, r);
        XrInstanceProperties ip{XR_TYPE_INSTANCE_PROPERTIES};
        if (XR_SUCCEEDED(xrGetInstanceProperties(instance, &ip))) runtimeName = ip.runtimeName;
        if (timespec) {
            xrGetInstanceProcAddr(instance, "xrConvertTimespecTimeToTimeKHR",
                                  reinterpret_cast<PFN_xrVoidFunction*>(&convertTime));
        }

        XrSystemGetInfo sys{XR_TYPE_SYSTEM_GET_INFO};
        sys.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
        r = xrGetSystem(instance, &sys, &system);
        if (r == XR_ERROR_FORM_FACTOR_UNAVAILABLE) {
            return "the OpenXR runtime " + runtimeName + " sees no headset: connect and power it";
        }
        if (XR_FAILED(r)) return "no OpenXR system: " + resultName(instance, r);
        if (handTracking) {
            XrSystemHandTrackingPropertiesEXT ht{XR_TYPE_SYSTEM_HAND_TRACKING_PROPERTIES_EXT};
            XrSystemProperties sp{XR_TYPE_SYSTEM_PROPERTIES};
            sp.next = &ht;
            if (XR_FAILED(xrGetSystemProperties(instance, system, &sp)) ||
                !ht.supportsHandTracking) {
                handTracking = false;
            }
        }
        if (!headless) {
            return "the OpenXR runtime " + runtimeName +
                   " needs a graphics session (it does not offer XR_MND_headless); HandsOn's "
                   "OpenXR source runs headless only";
        }
        XrSessionCreateInfo sci{XR_TYPE_SESSION_CREATE_INFO};
        sci.systemId = system;
        r = xrCreateSession(instance, &sci, &session);
        if (XR_FAILED(r)) return "cannot start an OpenXR session: " + resultName(instance, r);

        XrReferenceSpaceCreateInfo rs{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
        rs.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_STAGE;
        rs.poseInReferenceSpace.orientation.w = 1.0f;
        if (XR_FAILED(xrCreateReferenceSpace(session, &rs, &space))) {
            rs.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
            r = xrCreateReferenceSpace(session, &rs, &space);
            if (XR_FAILED(r)) return "no OpenXR reference space: " + resultName(instance, r);
        }
        if (handTracking) {
            xrGetInstanceProcAddr(instance, "xrCreateHandTrackerEXT",
                                  reinterpret_cast<PFN_xrVoidFunction*>(&createHandTracker));
            xrGetInstanceProcAddr(instance, "xrDestroyHandTrackerEXT",
                                  reinterpret_cast<PFN_xrVoidFunction*>(&destroyHandTracker));
            xrGetInstanceProcAddr(instance, "xrLocateHandJointsEXT",
                                  reinterpret_cast<PFN_xrVoidFunction*>(&locateHandJoints));
            for (int i = 0; i < 2 && createHandTracker; ++i) {
                XrHandTrackerCreateInfoEXT hc{XR_TYPE_HAND_TRACKER_CREATE_INFO_EXT};
                hc.hand = i == 0 ? XR_HAND_LEFT_EXT : XR_HAND_RIGHT_EXT;
                hc.handJointSet = XR_HAND_JOINT_SET_DEFAULT_EXT;
                createHandTracker(session, &hc, &hands[static_cast<std::size_t>(i)]);
            }
        }
        if (options.controllers) {
            const std::string e = setUpActions();
            if (!e.empty()) return e;
        }
        return "";
    }

    std::string setUpActions() {
        XrActionSetCreateInfo asci{XR_TYPE_ACTION_SET_CREATE_INFO};
        std::strcpy(asci.actionSetName, "handson");
        std::strcpy(asci.localizedActionSetName, "HandsOn");
        XrResult r = xrCreateActionSet(instance, &asci, &actionSet);
        if (XR_FAILED(r)) return "cannot create OpenXR actions: " + resultName(instance, r);
        xrStringToPath(instance, "/user/hand/left", &handPaths[0]);
        xrStringToPath(instance, "/user/hand/right", &handPaths[1]);
        auto action = [&](const char* name, const char* label, XrActionType type, XrAction* out) {
            XrActionCreateInfo aci{XR_TYPE_ACTION_CREATE_INFO};
            std::strcpy(aci.actionName, name);
            std::strcpy(aci.localizedActionName, label);
            aci.actionType = type;
            aci.countSubactionPaths = 2;
            aci.subactionPaths = handPaths.data();
            return xrCreateAction(actionSet, &aci, out);
        };
        if (XR_FAILED(action("grip_pose", "Hand pose", XR_ACTION_TYPE_POSE_INPUT, &poseAction)) ||
            XR_FAILED(action("trigger", "Trigger", XR_ACTION_TYPE_FLOAT_INPUT, &triggerAction)) ||
            XR_FAILED(action("grip", "Grip", XR_ACTION_TYPE_FLOAT_INPUT, &gripAction))) {
            return "cannot create OpenXR actions";
        }
        auto path = [&](const char* p) {
            XrPath out = XR_NULL_PATH;
            xrStringToPath(instance, p, &out);
            return out;
        };
        // one set of bindings per controller the runtime may have: it takes those it knows
        struct Profile {
            const char* path;
            const char* trigger;  ///< .../input/<trigger>
            const char* squeeze;  ///< .../input/<squeeze>, or nullptr
        };
        const Profile profilesOffered[] = {
            {"/interaction_profiles/htc/vive_controller", "trigger/value", "squeeze/click"},
            {"/interaction_profiles/valve/index_controller", "trigger/value", "squeeze/value"},
            {"/interaction_profiles/oculus/touch_controller", "trigger/value", "squeeze/value"},
            {"/interaction_profiles/khr/simple_controller", "select/click", nullptr},
        };
        for (const Profile& p : profilesOffered) {
            std::vector<XrActionSuggestedBinding> bindings;
            for (const char* hand : {"/user/hand/left/input/", "/user/hand/right/input/"}) {
                const std::string h = hand;
                bindings.push_back({poseAction, path((h + "grip/pose").c_str())});
                bindings.push_back({triggerAction, path((h + p.trigger).c_str())});
                if (p.squeeze) bindings.push_back({gripAction, path((h + p.squeeze).c_str())});
            }
            XrInteractionProfileSuggestedBinding sb{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
            sb.interactionProfile = path(p.path);
            sb.countSuggestedBindings = static_cast<std::uint32_t>(bindings.size());
            sb.suggestedBindings = bindings.data();
            if (XR_SUCCEEDED(xrSuggestInteractionProfileBindings(instance, &sb))) {
                profiles += (profiles.empty() ? "" : ", ") + std::string(p.path);
            }
        }
        if (profiles.empty()) {
            return "the OpenXR runtime " + runtimeName +
                   " took none of the controller bindings (Vive, Index, Touch, simple)";
        }
        XrSessionActionSetsAttachInfo attach{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
        attach.countActionSets = 1;
        attach.actionSets = &actionSet;
        r = xrAttachSessionActionSets(session, &attach);
        if (XR_FAILED(r)) return "cannot attach the OpenXR actions: " + resultName(instance, r);
        for (std::size_t i = 0; i < 2; ++i) {
            XrActionSpaceCreateInfo sci{XR_TYPE_ACTION_SPACE_CREATE_INFO};
            sci.action = poseAction;
            sci.subactionPath = handPaths[i];
            sci.poseInActionSpace.orientation.w = 1.0f;
            xrCreateActionSpace(session, &sci, &controllerSpaces[i]);
        }
        return "";
    }
};

OpenXrTracker::OpenXrTracker(OpenXrOptions options)
    : TrackerBase(options.holdSeconds), options_(std::move(options)) {}

OpenXrTracker::~OpenXrTracker() {
    stop();
}

std::string OpenXrTracker::runtimeAvailability(bool* available) {
    XrResult r = XR_SUCCESS;
    const auto extensions = runtimeExtensions(&r);
    *available = XR_SUCCEEDED(r);
    if (r == XR_ERROR_RUNTIME_UNAVAILABLE || r == XR_ERROR_RUNTIME_FAILURE) return kNoRuntime;
    if (XR_FAILED(r)) return "the OpenXR loader failed: " + resultName(XR_NULL_HANDLE, r);
    return std::string("an OpenXR runtime is active") +
           (has(extensions, XR_EXT_HAND_TRACKING_EXTENSION_NAME) ? ", with hand tracking"
                                                                 : ", without hand tracking");
}

void OpenXrTracker::start() {
    if (thread_.joinable()) return;
    setState(TrackerState::Connecting, "starting OpenXR");
    auto session = std::make_unique<Session>();
    const std::string error = session->open(options_);
    if (!error.empty()) {
        setState(TrackerState::Error, error);
        return;
    }
    setDevice("OpenXR " + session->runtimeName);
    setState(TrackerState::Searching,
             "waiting for the OpenXR session to become ready" +
                 (session->profiles.empty() ? std::string()
                                            : "; controller bindings for " + session->profiles));
    session_ = std::move(session);
    stop_ = false;
    thread_ = std::thread([this] { run(); });
}

void OpenXrTracker::stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    session_.reset();
    setState(TrackerState::Stopped);
}

RecordingHeader OpenXrTracker::recordingHeader() const {
    RecordingHeader h;
    h.source = "openxr";
    h.device = status().device;
    h.frameRate = status().frameRate;
    h.mount = "openxr";
    h.mountTransform = options_.mount;
    return h;
}

ControllerFrame OpenXrTracker::latestControllers() const {
    std::lock_guard<std::mutex> lock(controllerMutex_);
    return controllers_;
}

void OpenXrTracker::run() {
    Session& s = *session_;
    while (!stop_) {
        XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
        while (xrPollEvent(s.instance, &event) == XR_SUCCESS) {
            if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) {
                const auto& change = reinterpret_cast<const XrEventDataSessionStateChanged&>(event);
                if (change.state == XR_SESSION_STATE_READY) {
                    XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
                    begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
                    if (XR_SUCCEEDED(xrBeginSession(s.session, &begin))) s.running = true;
                } else if (change.state == XR_SESSION_STATE_STOPPING) {
                    xrEndSession(s.session);
                    s.running = false;
                    setState(TrackerState::Searching, "the OpenXR session is paused");
                } else if (change.state == XR_SESSION_STATE_EXITING ||
                           change.state == XR_SESSION_STATE_LOSS_PENDING) {
                    setState(TrackerState::Error, "the OpenXR runtime ended the session");
                    return;
                }
            } else if (event.type == XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING) {
                setState(TrackerState::Error, "the OpenXR runtime is going away");
                return;
            }
            event = {XR_TYPE_EVENT_DATA_BUFFER};
        }
        if (!s.running) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            continue;
        }
        const auto tickStart = std::chrono::steady_clock::now();
        XrFrameState frameState{XR_TYPE_FRAME_STATE};
        const bool waited = XR_SUCCEEDED(xrWaitFrame(s.session, nullptr, &frameState));
        bool began = false;
        if (waited && s.frameCalls) {
            // a headless session may refuse frames (Monado: XR_ERROR_CALL_ORDER_INVALID): no
            // error, the frame calls are left out from then on
            began = XR_SUCCEEDED(xrBeginFrame(s.session, nullptr));
            if (!began) s.frameCalls = false;
        }
        // the predicted display time when it advances; else the runtime's time now
        XrTime when = waited ? frameState.predictedDisplayTime : 0;
        const bool paced = when > s.lastTime;
        if (!paced) when = s.now();
        if (when <= s.lastTime) {
            if (began) endFrame(s, frameState.predictedDisplayTime);
            if (!s.convertTime) {
                setState(TrackerState::Error,
                         "the OpenXR runtime " + s.runtimeName +
                             " gives no usable time: its predicted display time is 0 and it "
                             "offers no XR_KHR_convert_timespec_time");
                return;
            }
            pace(tickStart, options_.rateHz);
            continue;
        }
        s.lastTime = when;
        HandFrame frame;
        frame.timestamp = static_cast<double>(when - *s.firstTime) * 1e-9;
        for (std::size_t i = 0; i < 2 && s.handTracking && s.locateHandJoints; ++i) {
            if (s.hands[i] == XR_NULL_HANDLE) continue;
            std::array<XrHandJointLocationEXT, XR_HAND_JOINT_COUNT_EXT> joints{};
            XrHandJointLocationsEXT locations{XR_TYPE_HAND_JOINT_LOCATIONS_EXT};
            locations.jointCount = XR_HAND_JOINT_COUNT_EXT;
            locations.jointLocations = joints.data();
            XrHandJointsLocateInfoEXT li{XR_TYPE_HAND_JOINTS_LOCATE_INFO_EXT};
            li.baseSpace = s.space;
            li.time = when;
            if (XR_FAILED(s.locateHandJoints(s.hands[i], &li, &locations))) continue;
            OpenXrHandJoints in;
            in.side = i == 0 ? Side::Left : Side::Right;
            in.isActive = locations.isActive == XR_TRUE;
            for (int j = 0; j < kXrJointCount; ++j) {
                const XrHandJointLocationEXT& l = joints[static_cast<std::size_t>(j)];
                OpenXrJointLocation& out = in.joints[static_cast<std::size_t>(j)];
                out.pose = poseOf(l.pose);
                out.radius = l.radius;
                out.positionValid = (l.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT) != 0;
                out.orientationValid =
                    (l.locationFlags & XR_SPACE_LOCATION_ORIENTATION_VALID_BIT) != 0;
            }
            if (!in.isActive) continue;
            const OpenXrMapResult mapped = mapOpenXrHand(in, options_.mount);
            if (mapped.hand) {
                frame.hand(in.side) = mapped.hand;
            } else {
                reject(std::string(reasonName(mapped.reason)));
            }
        }
        if (s.actionSet != XR_NULL_HANDLE) {
            XrActiveActionSet active{s.actionSet, XR_NULL_PATH};
            XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
            sync.countActiveActionSets = 1;
            sync.activeActionSets = &active;
            ControllerFrame controllers;
            if (XR_SUCCEEDED(xrSyncActions(s.session, &sync))) {
                for (std::size_t i = 0; i < 2; ++i) {
                    XrSpaceLocation loc{XR_TYPE_SPACE_LOCATION};
                    if (s.controllerSpaces[i] == XR_NULL_HANDLE ||
                        XR_FAILED(xrLocateSpace(s.controllerSpaces[i], s.space, when, &loc)) ||
                        !(loc.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT)) {
                        continue;
                    }
                    ControllerState c;
                    const Pose p = poseOf(loc.pose);
                    c.pose.position = options_.mount.point(p.position);
                    c.pose.rotation = Quat(options_.mount.trackerToWorld.linear() *
                                           p.rotation.toRotationMatrix());
                    XrActionStateGetInfo gi{XR_TYPE_ACTION_STATE_GET_INFO};
                    gi.subactionPath = s.handPaths[i];
                    XrActionStateFloat value{XR_TYPE_ACTION_STATE_FLOAT};
                    gi.action = s.triggerAction;
                    if (XR_SUCCEEDED(xrGetActionStateFloat(s.session, &gi, &value))) {
                        c.trigger = value.currentState;
                    }
                    gi.action = s.gripAction;
                    if (XR_SUCCEEDED(xrGetActionStateFloat(s.session, &gi, &value)) &&
                        value.currentState > 0.5f) {
                        c.trigger = 1.0;  // the grip button grabs as the trigger does
                    }
                    controllers.controllers[i] = c;
                }
            }
            std::lock_guard<std::mutex> lock(controllerMutex_);
            controllers_ = controllers;
        }
        if (began) endFrame(s, frameState.predictedDisplayTime);
        deliver(frame);
        noteChanges(s, frame);
        // never faster than the runtime paces, nor than rateHz when it does not pace
        pace(tickStart, paced ? OpenXrOptions::kMaxRateHz : options_.rateHz);
    }
}

namespace {

bool sameHands(const HandFrame& a, const HandFrame& b) {
    for (Side side : kSides) {
        const auto& x = a.hand(side);
        const auto& y = b.hand(side);
        if (x.has_value() != y.has_value()) return false;
        if (!x) continue;
        if (x->palm.position != y->palm.position || x->wrist != y->wrist) return false;
        for (std::size_t f = 0; f < x->fingers.size(); ++f)
            for (std::size_t j = 0; j < x->fingers[f].joints.size(); ++j)
                if (x->fingers[f].joints[j] != y->fingers[f].joints[j]) return false;
    }
    return true;
}

bool sameControllers(const ControllerFrame& a, const ControllerFrame& b) {
    for (std::size_t i = 0; i < 2; ++i) {
        const auto& x = a.controllers[i];
        const auto& y = b.controllers[i];
        if (x.has_value() != y.has_value()) return false;
        if (x && (x->pose.position != y->pose.position || x->trigger != y->trigger)) return false;
    }
    return true;
}

}  // namespace

void OpenXrTracker::noteChanges(Session& s, const HandFrame& frame) {
    // real tracking is never bit-still: hands and wands that repeat exactly for a second are a
    // source that stopped (Monado's remote driver keeps its last state when its client goes)
    const ControllerFrame wands = latestControllers();
    const auto now = std::chrono::steady_clock::now();
    const bool moved = !s.previous || !sameHands(*s.previous, frame) ||
                       !sameControllers(s.previousControllers, wands);
    s.previous = frame;
    s.previousControllers = wands;
    if (moved || frame.handCount() == 0) {
        s.changedAt = now;
        if (s.frozen) {
            s.frozen = false;
            setStale("");
        }
        return;
    }
    const double still = std::chrono::duration<double>(now - s.changedAt).count();
    if (still >= kFrozenSeconds) {
        s.frozen = true;
        char text[200];
        std::snprintf(text, sizeof text,
                      "the OpenXR runtime has repeated the same hands for %.1f s: its tracking "
                      "source seems to have stopped",
                      still);
        setStale(text);
    }
}

void OpenXrTracker::endFrame(Session& s, std::int64_t displayTime) {
    XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
    end.displayTime = displayTime;
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    if (XR_FAILED(xrEndFrame(s.session, &end))) s.frameCalls = false;
}

void OpenXrTracker::pace(std::chrono::steady_clock::time_point since, double rateHz) {
    const auto period = std::chrono::duration<double>(1.0 / std::max(1.0, rateHz));
    std::this_thread::sleep_until(
        since + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period));
}

}  // namespace handson
