#include <cmath>

#include <gtest/gtest.h>

#include "report/svg_chart.hpp"

using namespace skillforge::kernel;

TEST(SvgChart, DrawsEverySeriesWithItsLegend) {
  Chart chart;
  chart.title = "fitness <of> run";
  chart.series.push_back({"each", "blue", true, {0, 1, 2}, {-5, -3, -4}});
  chart.series.push_back({"best", "red", false, {0, 1, 2}, {-5, -3, -3}});
  const std::string svg = renderSvg(chart);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("fitness &lt;of&gt; run"), std::string::npos);  // escaped
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find(">each<"), std::string::npos);
  EXPECT_NE(svg.find(">best<"), std::string::npos);
}

TEST(SvgChart, SurvivesEmptyAndNonFiniteData) {
  Chart chart;
  chart.series.push_back({"nothing", "red", false, {}, {}});
  chart.series.push_back({"nan", "red", true, {0, 1}, {NAN, INFINITY}});
  EXPECT_NE(renderSvg(chart).find("</svg>"), std::string::npos);
}
