// Screenshot baselines: each built-in scene, and the overlays, drawn offscreen exactly as
// `handson-cli render` draws them, compared with tests/baselines/NAME.png with a tolerance (the
// software rasteriser may differ by a few levels between machines). A failing comparison saves
// the image it got (and the difference) under the build folder. HANDSON_UPDATE_BASELINES=1
// rewrites the baselines from what is drawn now (look at them before committing).

#include <gtest/gtest.h>
#include <handson/display/Display.h>
#include <handson/view/RenderScene.h>

#include <QColor>
#include <QCoreApplication>
#include <QImage>

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace handson {
namespace {

struct Shot {
    const char* name;
    const char* scene;
    const char* task;
    const char* overlays;
    const char* camera;
};

const Shot kShots[] = {
    {"workbench", "workbench", "place-all", "none", "trainee"},
    {"a320-engine", "a320-engine", "oil-filter-cover", "none", "trainee"},
    {"race-car", "race-car", "front-hubs-and-wing", "none", "overview"},
    {"workbench-overlays", "workbench", "place-all", "all", "closeup"},
    {"a320-engine-grasp", "a320-engine", "igniter-plug", "grasp,pair,contacts", "closeup"},
};

struct Difference {
    double meanAbs = 0.0;         ///< mean absolute difference per channel (0-255)
    double differingShare = 0.0;  ///< share of pixels off by more than 32 in some channel
    QImage map;                   ///< white where pixels differ
};

Difference compare(const QImage& a, const QImage& b) {
    Difference d;
    d.map = QImage(a.size(), QImage::Format_RGB32);
    d.map.fill(Qt::black);
    long differing = 0;
    double sum = 0.0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
            const int dr = std::abs(p.red() - q.red()), dg = std::abs(p.green() - q.green()),
                      db = std::abs(p.blue() - q.blue());
            sum += dr + dg + db;
            if (std::max({dr, dg, db}) > 32) {
                ++differing;
                d.map.setPixelColor(x, y, Qt::white);
            }
        }
    }
    const double n = static_cast<double>(a.width()) * a.height();
    d.meanAbs = sum / (3.0 * n);
    d.differingShare = static_cast<double>(differing) / n;
    return d;
}

// the tolerance: a few levels on average, under 1.5 % of the pixels visibly different
constexpr double kMeanAbs = 4.0;
constexpr double kDiffering = 0.015;

class Screenshots : public ::testing::TestWithParam<Shot> {
  protected:
    static void SetUpTestSuite() {
        std::string why;
        ASSERT_TRUE(ensureDisplay(&why)) << why;
        view_ = new view::SceneView;
    }
    static void TearDownTestSuite() {
        delete view_;
        view_ = nullptr;
    }
    static QImage render(const Shot& s, const std::filesystem::path& file) {
        view::RenderRequest r;
        r.scene = s.scene;
        r.task = s.task;
        r.overlays = view::Overlays::parse(s.overlays);
        r.camera = view::cameraPresetFromName(s.camera);
        r.width = 480;
        r.height = 270;
        view::renderScene(*view_, r, file.string());
        return QImage(QString::fromStdString(file.string())).convertToFormat(QImage::Format_RGB32);
    }
    static view::SceneView* view_;
};
view::SceneView* Screenshots::view_ = nullptr;

std::filesystem::path outDir() {
    const auto d = std::filesystem::path(HANDSON_BINARY_DIR) / "screenshots";
    std::filesystem::create_directories(d);
    return d;
}

TEST_P(Screenshots, MatchTheBaseline) {
    const Shot& s = GetParam();
    const auto got = outDir() / (std::string(s.name) + ".png");
    const QImage image = render(s, got);
    ASSERT_FALSE(image.isNull());
    const auto baseline =
        std::filesystem::path(HANDSON_BASELINES_DIR) / (std::string(s.name) + ".png");
    if (const char* update = std::getenv("HANDSON_UPDATE_BASELINES"); update && *update == '1') {
        std::filesystem::copy_file(got, baseline,
                                   std::filesystem::copy_options::overwrite_existing);
        GTEST_SKIP() << "baseline rewritten: " << baseline;
    }
    ASSERT_TRUE(std::filesystem::exists(baseline))
        << "no baseline " << baseline << " (the image drawn now: " << got << ")";
    const QImage expected =
        QImage(QString::fromStdString(baseline.string())).convertToFormat(QImage::Format_RGB32);
    ASSERT_EQ(expected.size(), image.size());
    const Difference d = compare(image, expected);
    const bool ok = d.meanAbs <= kMeanAbs && d.differingShare <= kDiffering;
    if (!ok) {
        const auto failed = outDir() / (std::string(s.name) + "-FAILED.png");
        const auto map = outDir() / (std::string(s.name) + "-difference.png");
        image.save(QString::fromStdString(failed.string()));
        d.map.save(QString::fromStdString(map.string()));
        ADD_FAILURE() << s.name << ": differs from " << baseline << " (mean " << d.meanAbs
                      << " levels, " << 100.0 * d.differingShare << " % of pixels); got " << failed
                      << ", difference " << map;
    }
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, Screenshots, ::testing::ValuesIn(kShots),
                         [](const ::testing::TestParamInfo<Shot>& shot) {
                             std::string n = shot.param.name;
                             for (char& c : n)
                                 if (c == '-') c = '_';
                             return n;
                         });

// the comparison can fail: another scene, the same scene without its overlays, are caught
TEST_F(Screenshots, TheComparisonTellsDifferentPicturesApart) {
    const QImage a = render(kShots[0], outDir() / "check-a.png");
    const QImage b = render(kShots[1], outDir() / "check-b.png");
    const QImage c = render(kShots[3], outDir() / "check-c.png");
    Shot plain = kShots[3];
    plain.overlays = "none";
    const QImage d = render(plain, outDir() / "check-d.png");
    const QImage a2 = render(kShots[0], outDir() / "check-a2.png");
    const auto same = compare(a, a2);
    EXPECT_EQ(same.meanAbs, 0.0) << "the same picture twice differs: rendering is not repeatable";
    const auto scenes = compare(a, b);
    EXPECT_TRUE(scenes.meanAbs > kMeanAbs || scenes.differingShare > kDiffering);
    const auto overlays = compare(c, d);
    EXPECT_GT(overlays.differingShare, kDiffering) << "the overlays are not visible";
}

}  // namespace
}  // namespace handson

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
