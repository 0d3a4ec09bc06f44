// Chapters 1.1–2 in the slides' own notation, in both languages: the panel and caption
// strings the demos print through _() carry the slides' words and letters, in English and in
// French, and a vector parameter lists its components in the order it names them (a quaternion
// w first, as the slide writes Q = w + x·i + y·j + z·k). Every expected text is the slide's own
// (/work/shared/seed), never read back from the catalog.
#include <gtest/gtest.h>

#include <string>

#include "app/params.hpp"
#include "core/errors.hpp"
#include "core/language.hpp"
#include "test_config.hpp"

using namespace ms;
using i18n::Language;

namespace {

struct Speak {
    explicit Speak(Language l) { i18n::init(l, MATHSYNTH_LOCALE_DIR); }
    ~Speak() { i18n::select(Language::English); }
};

// `msgid` as the panel shows it in `lang` holds every one of `words`.
::testing::AssertionResult says(Language lang, const char* msgid, std::initializer_list<const char*> words) {
    Speak s(lang);
    const std::string shown = i18n::tr(std::string(msgid));
    for (const char* w : words)
        if (shown.find(w) == std::string::npos)
            return ::testing::AssertionFailure() << "'" << w << "' missing from "
                                                 << (lang == Language::French ? "French" : "English") << ": " << shown;
    return ::testing::AssertionSuccess();
}

std::string rangeOf(Param& p) { return p.rangeString(); }

}  // namespace

TEST(GeomNotation, QuaternionParameterListsWFirst) {
    glm::vec4 q{1, 0, 0, 0}, point{0, 0, 0, 1};
    Params p;
    Param& quat = p.addVec4("quat", &q, {1, 0, 0, 0}, -1, 1).components("w,x,y,z");
    Param& plain = p.addVec4("point", &point, {0, 0, 0, 1}, -1, 1);
    EXPECT_EQ(rangeOf(quat), "w,x,y,z each in [-1, 1]");
    EXPECT_EQ(rangeOf(plain), "x,y,z,w each in [-1, 1]");  // a homogeneous point keeps (x, y, z, w)
    // The error for a wrong value names the components in the same order.
    try {
        p.set("quat", "1,0");
        FAIL() << "two numbers accepted for a quaternion";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("w,x,y,z each in [-1, 1]"), std::string::npos) << e.what();
    }
    Speak fr(Language::French);
    EXPECT_EQ(rangeOf(quat), "w,x,y,z, chacun dans [-1, 1]");
}

TEST(GeomNotation, TransformsShowTheRemarkAndTheRotationsBlockForm) {
    // Slide "Appliquer une transformation", remark; slide "Les rotations": « Matrice de la forme ».
    EXPECT_TRUE(says(Language::English,
                     "In 3D space the matrices are of size 4 × 4 (slide « Appliquer une transformation », remark).",
                     {"4 × 4"}));
    EXPECT_TRUE(says(Language::French,
                     "In 3D space the matrices are of size 4 × 4 (slide « Appliquer une transformation », remark).",
                     {"dans un espace à 3 dimensions, les matrices sont de taille 4 × 4"}));
    EXPECT_TRUE(says(Language::French, "A rotation: a matrix of the form", {"matrice de la forme"}));
}

TEST(GeomNotation, QEqualsTpCaptionNamesOpenGLDirect3DAndLinearSoFast) {
    const char* caption =
        "To apply a transformation, multiply the point's vector by its matrix: q = T·p, 4 × 4 matrices in 3D space; "
        "with w = 1, the "
        "column t moves the point. OpenGL and Direct3D use this matrix form: linear computation, hence fast.";
    EXPECT_TRUE(says(Language::English, caption,
                     {"q = T·p", "OpenGL and Direct3D", "linear computation, hence fast", "4 × 4"}));
    EXPECT_TRUE(
        says(Language::French, caption,
             {"q = T·p", "OpenGL et Direct3D", "forme matricielle", "calcul linéaire donc rapide", "de taille 4 × 4"}));
}

TEST(GeomNotation, ProjectionsKeepFForTheSlideAndNameTheCavalierPerspective) {
    const char* ortho = "Seed: orthographic, « it corresponds to the perspective cavalière » (cavalier perspective)";
    EXPECT_TRUE(says(Language::English, ortho, {"cavalier perspective", "perspective cavalière"}));
    EXPECT_TRUE(says(Language::French, ortho, {"elle correspond à la perspective cavalière"}));
    const char* frustum =
        "= glFrustum(−right, right, −top, top, near, far) with top = near·tan(fovy/2) = {1}, right = top·aspect = {2}";
    for (Language l : {Language::English, Language::French}) {
        EXPECT_TRUE(says(l, frustum, {"near, far)", "top = near·tan(fovy/2)"}));
        Speak s(l);
        EXPECT_EQ(i18n::tr(std::string(frustum)).find(" t = "), std::string::npos) << "t is the blend's letter only";
    }
    EXPECT_TRUE(says(
        Language::French,
        "Beyond the slide: OpenGL's planes near and far; f stays the slide's « distance f de l'origine suivant k ».",
        {"Au-delà de la diapositive", "une distance f de l'origine suivant k"}));
}

TEST(GeomNotation, RotationsUseTheSlidesLettersAndRemarks) {
    // Chapter 1.2's letters for the elementary rotations: α about i, β about j, γ about k.
    const char* convention =
        "zyx: yaw-pitch-roll R_k(γ)·R_j(β)·R_i(α), the slide's aeronautical Euler angles; xyz: Cardan angles "
        "R_i(α)·R_j(β)·R_k(γ); "
        "zxz: proper Euler R_k(γ)·R_i(α)·R_k(γ′)";
    EXPECT_TRUE(says(Language::English, convention, {"R_k(γ)·R_j(β)·R_i(α)", "aeronautical"}));
    EXPECT_TRUE(says(Language::French, convention, {"R_k(γ)·R_j(β)·R_i(α)", "aéronautiques", "Cardan"}));
    // "nautiques" told apart from "aéronautiques", in the slide's words.
    const char* named =
        "The slide's conventions: « angle d'Euler nautiques, aéronautiques, angles de Cardan ». Here zyx is the "
        "aeronautical one "
        "(yaw, pitch, roll), xyz Cardan's; zxz, proper Euler, is beyond the slide; the nautical one is not shown.";
    EXPECT_TRUE(
        says(Language::English, named,
             {"« angle d'Euler nautiques, aéronautiques, angles de Cardan »", "the nautical one is not shown"}));
    EXPECT_TRUE(
        says(Language::French, named,
             {"« angle d'Euler nautiques, aéronautiques, angles de Cardan »", "la nautique n'est pas montrée"}));
    // The synthesis table's preset captions carry the slide's uses of each representation.
    EXPECT_TRUE(says(Language::French,
                     "Euler angles, used in robotics and aeronautics, are ambiguous: two different triplets give one "
                     "and the same matrix.",
                     {"robotique", "aéronautique"}));
    EXPECT_TRUE(says(Language::French,
                     "Axis-angle, used in mechanics, is ambiguous: a half turn about u is the same rotation as a half "
                     "turn about −u.",
                     {"mécanique"}));
    EXPECT_TRUE(says(Language::French,
                     "The rotation matrix, the « universal » linear representation, is not ambiguous: one rotation, "
                     "exactly one matrix.",
                     {"représentation linéaire « universelle »"}));
    const char* quat =
        "Quaternions, a generalisation of complex numbers to 4 components, Q = w + x·i + y·j + z·k, are ambiguous: Q "
        "and −Q give the "
        "same rotation.";
    EXPECT_TRUE(says(Language::English, quat,
                     {"generalisation of complex numbers to 4 components", "Q = w + x·i + y·j + z·k"}));
    EXPECT_TRUE(says(Language::French, quat,
                     {"généralisation des nombres complexes à 4 composantes", "Q = w + x·i + y·j + z·k"}));
    // The pitch is β now; θ is left to the axis-angle angle alone, which the slide leaves unnamed.
    EXPECT_TRUE(says(Language::French, "Gimbal: ω = J·({1}', {2}', {3}'), J = [u1 u2 u3]", {"({1}', {2}', {3}')"}));
    EXPECT_TRUE(says(Language::French,
                     "The slide: « un axe de rotation instantané et un angle »; it names no letter, θ is the suite's.",
                     {"« un axe de rotation instantané et un angle »", "θ"}));
    EXPECT_TRUE(says(Language::French, "3 numbers: γ, β, α (Z-Y-X).", {"γ, β, α"}));
    // Where the suite goes beyond the slide, it says so in the slide's words.
    EXPECT_TRUE(says(
        Language::French,
        "Beyond the slide, which gives quaternions « pour animer de manière fluide »: the interpolations themselves.",
        {"Au-delà de la diapositive", "« pour animer de manière fluide »"}));
}
