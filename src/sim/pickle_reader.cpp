#include "sim/pickle_reader.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <unordered_map>

#include "core/error.hpp"

namespace tango::sim {
namespace {

using Kind = PickleValue::Kind;

class Machine {
 public:
  Machine(const std::string& bytes, const std::vector<std::string>& allowed, const std::string& origin)
      : in_(bytes), allowed_(allowed), origin_(origin) {}

  PickleDocument run() {
    require(in_.size() <= kMaxPickleBytes, "{}: pickle of {} bytes: expected at most {}", origin_, in_.size(),
            kMaxPickleBytes);
    while (true) {
      op_at_ = at_;
      const auto op = static_cast<unsigned char>(take(1)[0]);
      if (op == '.') break;  // STOP
      step(op);
    }
    require(stack_.size() == 1 && marks_.empty(), "{}: pickle STOP at byte {} with {} values and {} marks: expected one "
            "value", origin_, op_at_, stack_.size(), marks_.size());
    require(at_ == in_.size(), "{}: {} bytes after the pickle's STOP", origin_, in_.size() - at_);
    doc_.root = stack_.back();
    return std::move(doc_);
  }

 private:
  PickleValue* make(Kind kind) {
    doc_.values.push_back(std::make_unique<PickleValue>());
    doc_.values.back()->kind = kind;
    return doc_.values.back().get();
  }

  void step(unsigned char op) {
    switch (op) {
      case 0x80: {  // PROTO
        const int proto = static_cast<unsigned char>(take(1)[0]);
        require(proto == 2 || proto == 3, "{}: pickle protocol {}: expected 2 or 3", origin_, proto);
        return;
      }
      case '(': marks_.push_back(stack_.size()); return;                    // MARK
      case 'N': push(make(Kind::kNone)); return;                             // NONE
      case 0x88: case 0x89: {                                                // NEWTRUE, NEWFALSE
        auto v = make(Kind::kBool);
        v->boolean = op == 0x88;
        return push(v);
      }
      case 'K': return pushInt(static_cast<unsigned char>(take(1)[0]));      // BININT1
      case 'J': return pushInt(static_cast<std::int32_t>(le32()));           // BININT
      case 'G': {                                                            // BINFLOAT (big-endian)
        std::uint64_t bits = 0;
        for (char c : std::string(take(8), 8)) bits = (bits << 8) | static_cast<unsigned char>(c);
        auto v = make(Kind::kFloat);
        v->real = std::bit_cast<double>(bits);
        return push(v);
      }
      case 'C': return pushText(Kind::kBytes, static_cast<unsigned char>(take(1)[0]));  // SHORT_BINBYTES
      case 'X': return pushText(Kind::kString, le32());                                 // BINUNICODE
      case ')': return push(make(Kind::kTuple));                                        // EMPTY_TUPLE
      case 0x85: return pushSequence(Kind::kTuple, 1);                                  // TUPLE1
      case 0x87: return pushSequence(Kind::kTuple, 3);                                  // TUPLE3
      case 't': return pushSequence(Kind::kTuple, popMark());                           // TUPLE
      case ']': return push(make(Kind::kList));                                         // EMPTY_LIST
      case '}': return push(make(Kind::kDict));                                         // EMPTY_DICT
      case 'e': case 'u': {                                                  // APPENDS, SETITEMS
        const std::size_t n = popMark();
        const bool dict = op == 'u';
        require(!dict || n % 2 == 0, "{}: pickle SETITEMS at byte {} with {} values: expected key/value pairs", origin_,
                op_at_, n);
        need(n + 1);
        PickleValue* target = stack_[stack_.size() - n - 1];
        require(target->kind == (dict ? Kind::kDict : Kind::kList), "{}: pickle {} at byte {} on {}: expected a {}",
                origin_, dict ? "SETITEMS" : "APPENDS", op_at_, target->describe(), dict ? "dict" : "list");
        target->items.insert(target->items.end(), stack_.end() - static_cast<std::ptrdiff_t>(n), stack_.end());
        stack_.resize(stack_.size() - n);
        return;
      }
      case 'c': {  // GLOBAL
        const std::string module = line(), name = line();
        const std::string full = module + " " + name;
        require(std::find(allowed_.begin(), allowed_.end(), full) != allowed_.end(),
                "{}: pickle names '{}.{}' at byte {}: expected only data classes this reader knows", origin_, module,
                name, op_at_);
        auto v = make(Kind::kGlobal);
        v->text = full;
        return push(v);
      }
      case 'R': case 0x81: {  // REDUCE, NEWOBJ: callable/class, args tuple
        need(2);
        PickleValue* v = make(Kind::kObject);
        v->args = pop();
        v->callable = pop();
        require(v->callable->kind == Kind::kGlobal && v->args->kind == Kind::kTuple,
                "{}: pickle {} at byte {} of {} with {}: expected a class and an argument tuple", origin_,
                op == 'R' ? "REDUCE" : "NEWOBJ", op_at_, v->callable->describe(), v->args->describe());
        return push(v);
      }
      case 'b': {  // BUILD
        need(2);
        PickleRef state = pop();
        PickleValue* target = stack_.back();
        require(target->kind == Kind::kObject && !target->state,
                "{}: pickle BUILD at byte {} on {}: expected an object not built yet", origin_, op_at_,
                target->describe());
        target->state = state;
        return;
      }
      case 'q': return put(static_cast<unsigned char>(take(1)[0]));  // BINPUT
      case 'r': return put(le32());                                   // LONG_BINPUT
      case 'h': return get(static_cast<unsigned char>(take(1)[0]));  // BINGET
      case 'j': return get(le32());                                   // LONG_BINGET
      default:
        fail("{}: pickle opcode 0x{:02x} at byte {} is not supported (only the opcodes of the reference episode "
             "files are)", origin_, static_cast<unsigned>(op), op_at_);
    }
  }

  const char* take(std::size_t n) {
    require(n <= in_.size() - at_, "{}: pickle truncated at byte {} (opcode at byte {})", origin_, in_.size(), op_at_);
    at_ += n;
    return in_.data() + at_ - n;
  }
  std::uint32_t le32() {
    const char* p = take(4);
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
    return v;
  }
  std::string line() {
    const auto end = in_.find('\n', at_);
    require(end != std::string::npos && end - at_ <= 256, "{}: pickle GLOBAL at byte {} has no name line", origin_,
            op_at_);
    std::string s = in_.substr(at_, end - at_);
    at_ = end + 1;
    return s;
  }
  void need(std::size_t n) {
    const std::size_t floor = marks_.empty() ? 0 : marks_.back();
    require(stack_.size() >= floor + n, "{}: pickle stack underflow at byte {}", origin_, op_at_);
  }
  void push(PickleValue* v) { stack_.push_back(v); }
  PickleValue* pop() {
    PickleValue* v = stack_.back();
    stack_.pop_back();
    return v;
  }
  void pushInt(std::int64_t value) {
    auto v = make(Kind::kInt);
    v->integer = value;
    push(v);
  }
  void pushText(Kind kind, std::size_t n) {
    auto v = make(kind);
    v->text.assign(take(n), n);
    push(v);
  }
  // Values since the last mark, which is removed; their count.
  std::size_t popMark() {
    require(!marks_.empty(), "{}: pickle opcode at byte {} needs a MARK", origin_, op_at_);
    const std::size_t n = stack_.size() - marks_.back();
    marks_.pop_back();
    return n;
  }
  void pushSequence(Kind kind, std::size_t n) {
    need(n);  // TUPLE: its mark is already gone, and its values lay above it
    auto v = make(kind);
    v->items.assign(stack_.end() - static_cast<std::ptrdiff_t>(n), stack_.end());
    stack_.resize(stack_.size() - n);
    push(v);
  }
  void put(std::uint32_t index) {
    require(!stack_.empty(), "{}: pickle PUT at byte {} on an empty stack", origin_, op_at_);
    memo_[index] = stack_.back();
  }
  void get(std::uint32_t index) {
    const auto it = memo_.find(index);
    require(it != memo_.end(), "{}: pickle GET at byte {} of memo {}, which was never set", origin_, op_at_, index);
    push(it->second);
  }

  const std::string& in_;
  const std::vector<std::string>& allowed_;
  const std::string& origin_;
  std::size_t at_ = 0, op_at_ = 0;
  PickleDocument doc_;
  std::vector<PickleValue*> stack_;
  std::vector<std::size_t> marks_;
  std::unordered_map<std::uint32_t, PickleValue*> memo_;
};

}  // namespace

PickleRef PickleValue::get(const std::string& key) const {
  if (kind != Kind::kDict) return nullptr;
  for (std::size_t i = 0; i + 1 < items.size(); i += 2)
    if (items[i]->kind == Kind::kString && items[i]->text == key) return items[i + 1];
  return nullptr;
}

std::string PickleValue::describe() const {
  switch (kind) {
    case Kind::kNone: return "None";
    case Kind::kBool: return "bool";
    case Kind::kInt: return "int";
    case Kind::kFloat: return "float";
    case Kind::kString: return "str";
    case Kind::kBytes: return "bytes";
    case Kind::kTuple: return fmt::format("tuple of {}", items.size());
    case Kind::kList: return fmt::format("list of {}", items.size());
    case Kind::kDict: return "dict";
    case Kind::kGlobal: return "class " + text;
    case Kind::kObject: return "object " + (callable ? callable->text : std::string("?"));
  }
  return "?";
}

PickleDocument readPickle(const std::string& bytes, const std::vector<std::string>& allowed_globals,
                          const std::string& origin) {
  return Machine(bytes, allowed_globals, origin).run();
}

}  // namespace tango::sim
