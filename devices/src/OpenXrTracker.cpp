#include <handson/core/OpenXrHand.h>
#include <handson/devices/OpenXrTracker.h>

#include <openxr/openxr.h>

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
        const std::vector<XrActionSuggestedBinding> vive = {
            {poseAction, path("/user/hand/left/input/grip/pose")},
            {poseAction, path("/user/hand/right/input/grip/pose")},
            {triggerAction, path("/user/hand/left/input/trigger/value")},
            {triggerAction, path("/user/hand/right/input/trigger/value")},
            {gripAction, path("/user/hand/left/input/squeeze/click")},
            {gripAction, path("/user/hand/right/input/squeeze/click")},
        };
        XrInteractionProfileSuggestedBinding sb{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
        sb.interactionProfile = path("/interaction_profiles/htc/vive_controller");
        sb.countSuggestedBindings = static_cast<std::uint32_t>(vive.size());
        sb.suggestedBindings = vive.data();
        r = xrSuggestInteractionProfileBindings(instance, &sb);
        if (XR_FAILED(r))
            return "the runtime refused the Vive bindings: " + resultName(instance, r);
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
    setState(TrackerState::Searching, "waiting for the OpenXR session to become ready");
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
        XrFrameState frameState{XR_TYPE_FRAME_STATE};
        if (XR_FAILED(xrWaitFrame(s.session, nullptr, &frameState))) continue;
        xrBeginFrame(s.session, nullptr);
        const XrTime when = frameState.predictedDisplayTime;
        if (!s.firstTime) s.firstTime = when;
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
        XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
        end.displayTime = when;
        end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
        xrEndFrame(s.session, &end);
        deliver(frame);
    }
}

}  // namespace handson
