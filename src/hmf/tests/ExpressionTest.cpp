#include "core/Error.hpp"
#include "hmf/Expression.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace koppla;
using namespace koppla::hmf;

namespace {
double eval(std::string_view text) {
    return evaluate(
        text,
        [](std::string_view n) -> std::optional<double> {
            if (n == "a") return 2.0;
            if (n == "b_2") return 0.5;
            return std::nullopt;
        },
        "test");
}
} // namespace

TEST(Expression, Numbers) {
    EXPECT_DOUBLE_EQ(eval("3"), 3.0);
    EXPECT_DOUBLE_EQ(eval("1.5e-3"), 1.5e-3);
    EXPECT_DOUBLE_EQ(eval("2e+007"), 2e7);
    EXPECT_DOUBLE_EQ(eval(".25"), 0.25);
}

TEST(Expression, PrecedenceAndAssociativity) {
    EXPECT_DOUBLE_EQ(eval("1+2*3"), 7.0);
    EXPECT_DOUBLE_EQ(eval("(1+2)*3"), 9.0);
    EXPECT_DOUBLE_EQ(eval("8/4/2"), 1.0);
    EXPECT_DOUBLE_EQ(eval("10-4-3"), 3.0);
    EXPECT_DOUBLE_EQ(eval("2^3^2"), 512.0);
    EXPECT_DOUBLE_EQ(eval("-2^2"), -4.0);
    EXPECT_DOUBLE_EQ(eval("2^-1"), 0.5);
    EXPECT_DOUBLE_EQ(eval("--3"), 3.0);
    EXPECT_DOUBLE_EQ(eval(" 2 * ( a + b_2 ) "), 5.0);
    EXPECT_DOUBLE_EQ(eval("a^2*b_2"), 2.0);
}

TEST(Expression, Errors) {
    EXPECT_THROW(eval("1+"), Error);
    EXPECT_THROW(eval("(1+2"), Error);
    EXPECT_THROW(eval("1 2"), Error);
    EXPECT_THROW(eval("unknown*2"), Error);
    EXPECT_THROW(eval("1/0"), Error);
    EXPECT_THROW(eval(""), Error);
    try {
        eval("3*zz");
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("zz"), std::string::npos);
    }
}

// Nesting is recursion: 200 levels are fine, deeper is a clear error (not a stack overflow).
TEST(Expression, NestingIsBounded) {
    EXPECT_DOUBLE_EQ(eval(std::string(199, '(') + "a" + std::string(199, ')')), 2.0);
    EXPECT_DOUBLE_EQ(eval(std::string(198, '-') + "a"), 2.0); // an even count of signs
    for (const std::string& deep :
         {std::string(100000, '(') + "1" + std::string(100000, ')'), std::string(100000, '-') + "1",
          [] {
              std::string s = "2";
              for (int k = 0; k < 100000; ++k) s += "^2";
              return s;
          }()}) {
        try {
            eval(deep);
            FAIL() << "no error";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("nested more than 200 deep"), std::string::npos)
                << e.what();
        }
    }
}

TEST(Expression, PlainNumber) {
    EXPECT_TRUE(isPlainNumber("1e5"));
    EXPECT_TRUE(isPlainNumber(" -3.5 "));
    EXPECT_FALSE(isPlainNumber("a"));
    EXPECT_FALSE(isPlainNumber("1+2"));
}
