#include "hmf/Expression.hpp"

#include "core/Error.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace koppla::hmf {

namespace {

class Parser {
public:
    Parser(std::string_view text, const NameLookup& lookup, std::string_view context)
        : _text(text), _lookup(lookup), _context(context) {}

    double parse() {
        const double v = parseSum();
        skipSpace();
        if (_pos != _text.size()) error(fmt::format("unexpected '{}'", _text[_pos]));
        return v;
    }

private:
    // Parentheses, signs and powers nest by recursion: deeper than this is an error, not a
    // stack overflow (a model file is outside input).
    static constexpr int kMaxDepth = 200;
    struct Nested {
        Parser& parser;
        explicit Nested(Parser& p) : parser(p) {
            if (++parser._depth > kMaxDepth)
                parser.error(fmt::format("nested more than {} deep", kMaxDepth));
        }
        ~Nested() { --parser._depth; }
        Nested(const Nested&) = delete;
        Nested& operator=(const Nested&) = delete;
    };

    [[noreturn]] void error(const std::string& what) const {
        throw Error(fmt::format("{}: {} in expression '{}'", _context, what, _text));
    }
    void skipSpace() {
        while (_pos < _text.size() && std::isspace(static_cast<unsigned char>(_text[_pos]))) ++_pos;
    }
    bool accept(char c) {
        skipSpace();
        if (_pos < _text.size() && _text[_pos] == c) {
            ++_pos;
            return true;
        }
        return false;
    }
    double parseSum() {
        double v = parseProduct();
        for (;;) {
            if (accept('+')) v += parseProduct();
            else if (accept('-')) v -= parseProduct();
            else return v;
        }
    }
    double parseProduct() {
        double v = parseUnary();
        for (;;) {
            if (accept('*')) v *= parseUnary();
            else if (accept('/')) v /= parseUnary();
            else return v;
        }
    }
    double parseUnary() {
        const Nested nested(*this);
        if (accept('-')) return -parseUnary();
        if (accept('+')) return parseUnary();
        return parsePower();
    }
    double parsePower() {
        const double base = parsePrimary();
        if (accept('^')) return std::pow(base, parseUnary()); // right-associative
        return base;
    }
    double parsePrimary() {
        skipSpace();
        if (_pos >= _text.size()) error("unexpected end");
        if (accept('(')) {
            const double v = parseSum();
            if (!accept(')')) error("missing ')'");
            return v;
        }
        const char c = _text[_pos];
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return parseNumber();
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return parseName();
        error(fmt::format("unexpected '{}'", c));
    }
    double parseNumber() {
        double v = 0.0;
        const char* begin = _text.data() + _pos;
        const char* end = _text.data() + _text.size();
        auto [ptr, ec] = std::from_chars(begin, end, v);
        if (ec == std::errc::result_out_of_range) error("number out of range");
        if (ec != std::errc()) error("bad number");
        _pos += std::size_t(ptr - begin);
        return v;
    }
    double parseName() {
        const std::size_t start = _pos;
        while (_pos < _text.size() &&
               (std::isalnum(static_cast<unsigned char>(_text[_pos])) || _text[_pos] == '_' ||
                _text[_pos] == '.' || _text[_pos] == '#'))
            ++_pos;
        const std::string_view name = _text.substr(start, _pos - start);
        if (auto v = _lookup ? _lookup(name) : std::nullopt) return *v;
        error(fmt::format("unknown name '{}'", name));
    }

    std::string_view _text;
    const NameLookup& _lookup;
    std::string_view _context;
    std::size_t _pos = 0;
    int _depth = 0;
};

} // namespace

double evaluate(std::string_view text, const NameLookup& lookup, std::string_view context) {
    Parser parser(text, lookup, context);
    const double v = parser.parse();
    KOPPLA_CHECK(std::isfinite(v), "{}: expression '{}' is not finite ({})", context, text, v);
    return v;
}

bool isPlainNumber(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
    if (!text.empty() && (text.front() == '-' || text.front() == '+')) text.remove_prefix(1);
    if (text.empty()) return false;
    double v = 0.0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    return ec == std::errc() && ptr == text.data() + text.size();
}

} // namespace koppla::hmf
