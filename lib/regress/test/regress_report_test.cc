// The JUnit XML a CI server reads: well-formed (libxml2 parses it), one testcase per case, the
// failure count and a failure message naming the case and the figure, special characters escaped.
#include "regress/regress_report.h"

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/xpath.h>

namespace valvemap::regress {
namespace {

// Evaluates `xpath` (a number or a string expression) on the parsed `xml`.
std::string XPathString(xmlDocPtr doc, const char* xpath) {
  xmlXPathContextPtr context = xmlXPathNewContext(doc);
  xmlXPathObjectPtr result = xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(xpath), context);
  xmlChar* text = xmlXPathCastToString(result);
  std::string value(reinterpret_cast<const char*>(text));
  xmlFree(text);
  xmlXPathFreeObject(result);
  xmlXPathFreeContext(context);
  return value;
}

TEST(RegressReportTest, JUnitIsWellFormedWithTheRightCounts) {
  Manifest manifest;
  manifest.path = "data/regress.toml";
  for (const char* name : {"fit", "zone&<co>", "export"}) {
    Case c;
    c.name = name;
    manifest.cases.push_back(c);
  }
  RegressionResult run;
  for (const Case& c : manifest.cases) run.cases.push_back(&c);
  run.results.resize(3);
  run.results[0] = {"fit", true, {}, "", 0.25};
  run.results[1] = {"zone&<co>", true, {CheckOutcome{}}, "case \"zone&<co>\": figure \"IoU\": the zone moved", 1.5};
  run.results[2] = {"export", false, {}, "case \"export\": step 1 (valvemap export) failed with exit code 3", 0.5};
  run.seconds = 2.0;

  const std::string xml = JUnitXml(manifest, run);
  xmlDocPtr doc = xmlReadMemory(xml.data(), static_cast<int>(xml.size()), "junit.xml", nullptr,
                                XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  ASSERT_NE(doc, nullptr) << "not well-formed:\n" << xml;
  EXPECT_EQ(XPathString(doc, "count(/testsuites/testsuite/testcase)"), "3");
  EXPECT_EQ(XPathString(doc, "/testsuites/testsuite/@tests"), "3");
  EXPECT_EQ(XPathString(doc, "/testsuites/testsuite/@failures"), "2");
  EXPECT_EQ(XPathString(doc, "/testsuites/@failures"), "2");
  EXPECT_EQ(XPathString(doc, "count(//testcase[failure])"), "2");
  EXPECT_EQ(XPathString(doc, "//testcase[@name='zone&<co>']/failure/@message"),
            "case \"zone&<co>\": figure \"IoU\": the zone moved");
  EXPECT_EQ(XPathString(doc, "//testcase[@name='zone&<co>']/failure/@type"), "regression");
  EXPECT_EQ(XPathString(doc, "//testcase[@name='export']/failure/@type"), "step");
  EXPECT_EQ(XPathString(doc, "//testcase[@name='fit']/@time"), "0.250");
  EXPECT_EQ(XPathString(doc, "/testsuites/testsuite/@time"), "2.000");
  xmlFreeDoc(doc);
}

}  // namespace
}  // namespace valvemap::regress
