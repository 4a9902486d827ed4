#pragma once
// The grasp matrix: what the hand can hold, measured. Shape families (box, cylinder, sphere,
// hex bolt, washer, thin plate, long shaft, disc, ring, handle) x sizes (3 mm to 60 cm) x
// masses (2 g to 10 kg) x grasp types (pinch, power, two hands) x carry speeds x tracking
// dropouts: each cell is one scripted trial (the part settles on the bench or its stand, a
// scripted hand reaches where it lies, grasps, lifts 10 cm, carries it 30 cm, puts it down and
// lets go), run with any interaction method and scored the same way for all of them.
// Used by `handson-cli grasp-matrix`, the grasp benchmark and the tests; docs/grasp-matrix.md
// has the table.

#include <handson/core/HandSettings.h>
#include <handson/core/PartShape.h>

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace handson::grasplab {

enum class Family { Box, Cylinder, Sphere, HexBolt, Washer, Plate, Shaft, Disc, Ring, Handle };
constexpr Family kFamilies[] = {Family::Box,    Family::Cylinder, Family::Sphere, Family::HexBolt,
                                Family::Washer, Family::Plate,    Family::Shaft,  Family::Disc,
                                Family::Ring,   Family::Handle};
std::string_view familyName(Family f);
std::optional<Family> familyFromName(std::string_view name);

/// How the hand takes the part.
enum class GraspType {
    Pinch,    ///< thumb and index pads (horizontal, or vertical at the rim of a flat part)
    Tripod,   ///< the thumb against the index and middle pads together (a part 30-60 mm across)
    Power,    ///< palm on the part, fingers wrapped round it (bars, handles, balls)
    TwoHand,  ///< both hands: a pinch each at either end, or the palms pressing opposite faces
    Hook,     ///< fingers curled under a handle, the palm and thumb off it (a case carried)
    Lateral,  ///< the thumb's pad on the side of the curled index (a key, a plate's rim)
};
constexpr GraspType kGraspTypes[] = {GraspType::Pinch,   GraspType::Tripod, GraspType::Power,
                                     GraspType::TwoHand, GraspType::Hook,   GraspType::Lateral};
std::string_view graspTypeName(GraspType g);

/// One trial of the matrix.
struct Cell {
    Family family = Family::Box;
    double size = 0.05;  ///< m: the family's characteristic size (see docs/grasp-matrix.md)
    double mass = 0.1;   ///< kg
    GraspType grasp = GraspType::Pinch;
    double carrySpeed = 0.5;  ///< m/s, the peak speed of the 30 cm carry
    double dropout = 0.0;     ///< s the tracker loses the hands in the middle of the carry
    std::string label() const;
};

/// Whether a real hand holds the cell's part this way (what the success target counts): a
/// pinch holds up to 2 kg by its pads, a power grasp a bar or ball 15 to 70 mm across up to
/// 10 kg, two hands up to 10 kg; a part much wider than the open pinch needs two hands.
bool physicallyHoldable(const Cell& cell);

/// What happened in one trial.
struct Outcome {
    bool success = false;      ///< lifted, carried, and set down within 3 cm of the target
    bool lifted = false;       ///< at the end of the carry it was held up at the carry target
    bool heldThrough = false;  ///< held (grasped or bound) from the lift to the set-down
    long grasps = 0;
    long drops = 0;
    long flings = 0;
    double maxSlip = 0.0;              ///< m, the part's drift in the hand while held
    double maxExcessSpeed = 0.0;       ///< m/s, the part's speed over the hand's after a contact
    double benchPenetration = 0.0;     ///< m, deepest the part went into the bench or a stand
    double particlePenetration = 0.0;  ///< m, deepest a skin particle went into the part
    /// m: how far it moved, lying alone, from 0.3 s after it was set down to 1 s (a part at
    /// rest stays put), and from where it was declared (a bolt lying on its head and shank tips
    /// onto the shank first)
    double restDrift = 0.0;
    double settleDrop = 0.0;
    bool onStand = false;     ///< it rests on a stand (a fixture), not on the bench
    double placeError = 0.0;  ///< m, where it rests at the end from where it was put
    /// how far it moved along the bench (m) and turned (degrees) from the moment the last hold
    /// ended to the end of the trial: a release leaves a part where it was put (the drop of a
    /// part let go a few millimetres above where it lands is not counted)
    double releaseShift = 0.0;
    double releaseTurn = 0.0;
    /// the digits of either hand that touched it during the carry: bit f for finger f (0 the
    /// thumb, 1 the index, 2 the middle, ...), bit 5 for the palm
    unsigned digitsCarrying = 0;
};

/// Runs one cell with one method. Deterministic: the same cell gives the same outcome, bit
/// for bit.
/// `trace` (may be null) gets one line a frame: time, grasp state, holders, contacts, grip
/// force and weight, the part's and the palm's positions.
/// `base`: the hand's settings the method is run with (its rules: HandSettings::graspRule,
/// gestureRule); the method is set from `method`.
Outcome runCell(const Cell& cell, InteractionMethod method, std::FILE* trace = nullptr,
                const HandSettings& base = {});

/// The full matrix (744 cells: 2,976 grasps with the four methods) and a quick one (46 cells:
/// every family, size and grasp type once) for the tests.
std::vector<Cell> standardMatrix();
std::vector<Cell> quickMatrix();

struct MatrixResult {
    Cell cell;
    InteractionMethod method = InteractionMethod::Ours;
    Outcome outcome;
    bool holdable = false;  ///< physicallyHoldable(cell), found once
};

/// Runs every cell with every method on `jobs` threads (0: the machine's cores); the results
/// come in cell-major, method-minor order whatever the thread count. `progress` (may be empty)
/// is told how many trials are done after each.
std::vector<MatrixResult> runMatrix(const std::vector<Cell>& cells,
                                    const std::vector<InteractionMethod>& methods, int jobs = 0,
                                    void (*progress)(long done, long total) = nullptr,
                                    const HandSettings& base = {});

/// Per method and family: holdable cells, and of them how many succeeded; drops, flings.
struct Tally {
    long cells = 0, holdable = 0, heldHoldable = 0, succeeded = 0, drops = 0, flings = 0;
    double maxSlip = 0.0, maxPenetration = 0.0;
    double rate() const { return holdable > 0 ? double(heldHoldable) / double(holdable) : 1.0; }
};
Tally tally(const std::vector<MatrixResult>& results, InteractionMethod method,
            std::optional<Family> family = std::nullopt);

/// The results as JSON (every trial, and the tallies) and as a Markdown table.
std::string matrixJson(const std::vector<MatrixResult>& results);
std::string matrixMarkdown(const std::vector<MatrixResult>& results);

}  // namespace handson::grasplab
