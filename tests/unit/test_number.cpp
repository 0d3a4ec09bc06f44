// The one number grammar (core/number.hpp) every flag and parameter uses.
#include <gtest/gtest.h>

#include <cfloat>

#include "core/errors.hpp"
#include "core/number.hpp"
#include "core/language.hpp"

using namespace ms::num;

TEST(NumberGrammar, AcceptsDecimalNumbers) {
    EXPECT_EQ(parseReal("0"), 0.0);
    EXPECT_EQ(parseReal("-2"), -2.0);
    EXPECT_EQ(parseReal("0.5"), 0.5);
    EXPECT_EQ(parseReal("1e-3"), 1e-3);
    EXPECT_EQ(parseReal("2.5E+2"), 250.0);  // what printf("%g") writes: the presets round-trip
    EXPECT_EQ(parseReal("007"), 7.0);
    EXPECT_EQ(parseInteger("16"), 16);
    EXPECT_EQ(parseInteger("-3"), -3);
    EXPECT_EQ(parseInteger("9223372036854775807"), 9223372036854775807LL);
    EXPECT_EQ(parseInteger("-9223372036854775808"), (-9223372036854775807LL - 1));
}

TEST(NumberGrammar, RefusesEverythingElse) {
    for (const char* bad : {"",    " 1",       "1 ",    "+1",     "0x10",      "0x1p3", "inf", "-inf", "nan",
                            "NaN", "infinity", "1e400", "-1e400", ".5",        "5.",    "1e",  "1e+",  "--1",
                            "1,5", "1_000",    "١",     "１",     "1\xC2\xA0", "\t1",   "1\n", "e3",   "-"})
        EXPECT_FALSE(parseReal(bad).has_value()) << "'" << bad << "'";
    for (const char* bad : {"", " 1", "1 ", "+1", "0x10", "1.0", "1e3", "4294967297x", "9223372036854775808",
                            "-9223372036854775809", "99999999999999999999999", "-", "１６"})
        EXPECT_FALSE(parseInteger(bad).has_value()) << "'" << bad << "'";
}

TEST(NumberGrammar, IntegersAreRangeCheckedBeforeTheyNarrow) {
    long long v = 0;
    // 2^32 + 1 was read as a long and cast to int: 1. It is out of range, never 1.
    EXPECT_EQ(readInteger("4294967297", 1, 4, v), Refusal::OutOfRange);
    EXPECT_EQ(readInteger("4294967302", 3, 256, v), Refusal::OutOfRange);
    EXPECT_EQ(readInteger("99999999999999999999", 1, 4, v), Refusal::OutOfRange);  // past 64 bits: still "out of range"
    EXPECT_EQ(readInteger("2.5", 1, 4, v), Refusal::NotAnInteger);
    EXPECT_EQ(readInteger("4", 1, 4, v), Refusal::None);
    EXPECT_EQ(v, 4);
}

TEST(NumberGrammar, RealsFitTheirTypeAndRange) {
    float f = 0.0f;
    EXPECT_EQ(readFloat("1e39", -FLT_MAX, FLT_MAX, f), Refusal::OutOfRange);  // finite as a double, not as a float
    EXPECT_EQ(readFloat("1e400", -FLT_MAX, FLT_MAX, f), Refusal::OutOfRange);
    EXPECT_EQ(readFloat("nan", 0.0f, 1.0f, f), Refusal::NotANumber);
    EXPECT_EQ(readFloat("0.1", 0.1f, 10.0f, f), Refusal::None);  // a declared minimum of 0.1f allows "0.1"
    EXPECT_EQ(f, 0.1f);
    double d = 0.0;
    EXPECT_EQ(readReal("86400.5", 0.0, 86400.0, d), Refusal::OutOfRange);
}

TEST(NumberGrammar, TheMessageQuotesTheWholeValueAndWhatIsAllowed) {
    try {
        throwIfRefused(Refusal::OutOfRange, "1x1", "--size", "WxH with 16 <= W, H <= 8192");
        FAIL();
    } catch (const ms::UsageError& e) {
        EXPECT_STREQ(e.what(), "bad value '1x1' for --size: out of range; allowed: WxH with 16 <= W, H <= 8192");
    }
    EXPECT_NE(refusalReason(Refusal::NotANumber).find("decimal"), std::string::npos);
}

// The numbers a person reads: "-0,000" was shown in matrices and vectors.
TEST(DisplayNumbers, NeverANegativeZero) {
    ms::i18n::select(ms::i18n::Language::English);
    EXPECT_EQ(displayReal(-0.0, 3), "0.000");
    EXPECT_EQ(displayReal(-0.0004, 3), "0.000");  // rounds to zero: no sign
    EXPECT_EQ(displayReal(-0.0005001, 3), "-0.001");  // rounds away from zero: its sign stays
    EXPECT_EQ(displayReal(-0.4, 0), "0");
    EXPECT_EQ(displayReal(-10.0, 0), "-10");
    EXPECT_EQ(displayReal(-2.5, 2), "-2.50");
    EXPECT_EQ(displayReal(1e-9, 2), "0.00");
    EXPECT_EQ(displayFormatted("%.1f°", -0.04), "0.0°");
    EXPECT_EQ(displayFormatted("x = %.2f m", -0.001), "x = 0.00 m");
    EXPECT_EQ(displayFormatted("%.3f", -1.25), "-1.250");
}

TEST(DisplayNumbers, TheLanguagesDecimalSeparator) {
    ms::i18n::select(ms::i18n::Language::French);
    EXPECT_EQ(displayReal(0.25, 3), "0,250");
    EXPECT_EQ(displayReal(-0.0001, 3), "0,000");  // not "-0,000"
    EXPECT_EQ(displayReal(-1.8, 3), "-1,800");
    EXPECT_EQ(displayFormatted("%.3f", 1.8), "1,800");
    ms::i18n::select(ms::i18n::Language::English);
    EXPECT_EQ(displayReal(0.25, 3), "0.250");
    EXPECT_EQ(displayFormatted("%.3f", 1.8), "1.800");
}
