#include "sim/pickle_reader.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sim/reference_fixtures.hpp"

namespace tango::sim {
namespace {

using Kind = PickleValue::Kind;

std::string errorOf(const std::string& bytes, const std::vector<std::string>& allowed = {"m C"}) {
  try {
    readPickle(bytes, allowed, "test.pkl");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(PickleReader, BuildsAnInertTreeWithSharedMemoValues) {
  // C.__new__(C) with state {'a': [1, 2.5, 'x'], 'b': <the same list>, 'c': (None, True, b'\x01')}
  test::PickleWriter p;
  p.op('\x80'), p.u8(2), p.global("m", "C"), p.op(')'), p.op('\x81'), p.op('}'), p.op('(');
  p.unicode("a"), p.op(']'), p.put(7), p.op('('), p.int1(1), p.real(2.5), p.unicode("x"), p.op('e');
  p.unicode("b"), p.get(7);
  p.unicode("c"), p.op('N'), p.op('\x88'), p.bytes("\x01"), p.op('\x87');
  p.op('u'), p.op('b'), p.op('.');
  const PickleDocument doc = readPickle(p.out, {"m C"}, "test.pkl");
  const PickleValue& obj = *doc.root;
  ASSERT_EQ(obj.kind, Kind::kObject);
  EXPECT_EQ(obj.callable->text, "m C");
  ASSERT_NE(obj.state, nullptr);
  const PickleRef a = obj.state->get("a");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->kind, Kind::kList);
  ASSERT_EQ(a->items.size(), 3u);
  EXPECT_EQ(a->items[0]->integer, 1);
  EXPECT_EQ(a->items[1]->real, 2.5);
  EXPECT_EQ(a->items[2]->text, "x");
  EXPECT_EQ(obj.state->get("b"), a);  // one object, as the pickle's memo says
  const PickleRef c = obj.state->get("c");
  ASSERT_EQ(c->items.size(), 3u);
  EXPECT_EQ(c->items[0]->kind, Kind::kNone);
  EXPECT_TRUE(c->items[1]->boolean);
  EXPECT_EQ(c->items[2]->text, "\x01");
  EXPECT_EQ(obj.state->get("zz"), nullptr);
}

TEST(PickleReader, RejectsWhatTheReferenceFilesDoNotUse) {
  // Protocol 4, unknown globals, other opcodes (INT 'I', FRAME 0x95, the code-running ones).
  EXPECT_NE(errorOf("\x80\x04N.").find("protocol 4"), std::string::npos);
  EXPECT_NE(errorOf("\x80\x03" "cos\nsystem\n.").find("'os.system'"), std::string::npos);
  EXPECT_NE(errorOf("\x80\x03I1\n.").find("opcode 0x49 at byte 2"), std::string::npos);
  EXPECT_NE(errorOf("\x80\x03\x95").find("opcode 0x95"), std::string::npos);
  EXPECT_NE(errorOf(std::string("\x80\x03N\x8c\x01x.", 7)).find("opcode 0x8c"), std::string::npos);
}

TEST(PickleReader, RejectsMalformedStreams) {
  EXPECT_NE(errorOf("\x80\x03").find("truncated"), std::string::npos);                 // no STOP
  EXPECT_NE(errorOf("\x80\x03X\xff\x00\x00\x00ab.").find("truncated"), std::string::npos);  // string past the end
  EXPECT_NE(errorOf("\x80\x03R.").find("underflow"), std::string::npos);
  EXPECT_NE(errorOf("\x80\x03NN.").find("2 values"), std::string::npos);
  EXPECT_NE(errorOf("\x80\x03t.").find("needs a MARK"), std::string::npos);
  EXPECT_NE(errorOf("\x80\x03h\x05.").find("memo 5"), std::string::npos);
  EXPECT_NE(errorOf("\x80\x03N.junk").find("4 bytes after"), std::string::npos);
  EXPECT_NE(errorOf("\x80\x03NNb.").find("BUILD"), std::string::npos);      // BUILD on None
  EXPECT_NE(errorOf("\x80\x03N(Ne.").find("APPENDS"), std::string::npos);   // APPENDS on None
  EXPECT_NE(errorOf("\x80\x03}(N.").find("2 values and 1 marks"), std::string::npos);
  EXPECT_NE(errorOf("\x80\x03}(Nu.").find("key/value pairs"), std::string::npos);
  EXPECT_NE(errorOf("\x80\x03NNR.").find("expected a class"), std::string::npos);  // REDUCE of None
  EXPECT_NE(errorOf("c" + std::string(300, 'a') + "\n").find("no name line"), std::string::npos);
}

}  // namespace
}  // namespace tango::sim
