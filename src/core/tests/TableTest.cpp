#include "core/Error.hpp"
#include "core/Table.hpp"

#include <gtest/gtest.h>

using namespace koppla;

TEST(Table, ParsesHeaderUnitsRowAndNumbers) {
    const Table t = parseCsv("time,a#b#Value\ns,m\n0,1.5\n0.1, -2e-3\n", "mem");
    ASSERT_EQ(t.columnCount(), 2u);
    EXPECT_EQ(t.names[1], "a#b#Value");
    ASSERT_EQ(t.rowCount(), 2u);
    EXPECT_DOUBLE_EQ(t.columns[1][1], -2e-3);
}

TEST(Table, HeaderlessFileLikeHopsanHvd) {
    const Table t = parseCsv("0.000000e+00,1.000000e+01\n 9.770000e-03, 9.999533e+00\n", "x.hvd");
    ASSERT_EQ(t.columnCount(), 2u);
    EXPECT_DOUBLE_EQ(t.columns[0][1], 9.77e-3);
    EXPECT_TRUE(t.names[0].empty());
}

TEST(Table, RaggedRowNamesFileAndLine) {
    try {
        parseCsv("1,2\n3\n", "data.csv");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("data.csv:2"), std::string::npos) << e.what();
    }
}

TEST(Table, TextAfterDataIsAnError) {
    EXPECT_THROW(parseCsv("1,2\nfoo,bar\n", "d.csv"), Error);
}

TEST(Table, MissingFileIsAnError) {
    EXPECT_THROW(readCsv("/nonexistent/file.csv"), Error);
}
