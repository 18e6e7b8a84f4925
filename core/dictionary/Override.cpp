#include "dictionary/Override.hpp"

#include "InputError.hpp"

#include <cctype>

namespace numels::dictionary {

namespace {

bool isDigits(const std::string& s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// KEY: name ( "." name | "[" digits "]" )*, a name being anything but . [ ] and blanks.
std::vector<OverridePart> parseKey(const std::string& key, const std::string& assignment) {
    auto fail = [&](const std::string& why) {
        throw InputError("--set " + assignment + ": malformed KEY \"" + key + "\": " + why +
                         " (write e.g. mesh.blocks.0.cells or mesh.blocks[0].cells)");
    };
    if (key.empty()) fail("the key is empty");
    enum class After { start, dot, name, index } state = After::start;
    std::vector<OverridePart> parts;
    std::size_t i = 0;
    while (i < key.size()) {
        const char c = key[i];
        if (std::isspace(static_cast<unsigned char>(c))) fail("it holds a blank; put no spaces in KEY or around \"=\"");
        if (c == '.') {
            if (state == After::start) fail("it starts with a dot");
            if (state == After::dot) fail("two dots with no name between them");
            state = After::dot;
            ++i;
        } else if (c == '[') {
            if (state == After::start) fail("it starts with \"[\"; an index follows the name of its array");
            if (state == After::dot) fail("\"[\" right after a dot; write a.0 or a[0], not a.[0]");
            const std::size_t close = key.find(']', i);
            if (close == std::string::npos) fail("\"[\" without a closing \"]\"");
            const std::string index = key.substr(i + 1, close - i - 1);
            if (!isDigits(index)) fail("expected an index (digits) in [], found [" + index + "]");
            parts.push_back({index, true});
            state = After::index;
            i = close + 1;
        } else if (c == ']') {
            fail("\"]\" without an opening \"[\"");
        } else {
            if (state == After::index)
                fail("expected \".\" or \"[\" after [" + parts.back().name + "], found \"" + std::string(1, c) + "\"");
            std::size_t end = i;
            while (end < key.size() && key[end] != '.' && key[end] != '[' && key[end] != ']' &&
                   !std::isspace(static_cast<unsigned char>(key[end])))
                ++end;
            parts.push_back({key.substr(i, end - i), false});
            state = After::name;
            i = end;
        }
    }
    if (state == After::dot) fail("it ends with a dot");
    return parts;
}

}  // namespace

std::string jsonNumberSpelling(const std::string& text) {
    // [+-] digits* [. digits*] [(e|E) [+-] digits+], with at least one digit before the exponent.
    std::size_t i = 0;
    std::string sign;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) {
        if (text[i] == '-') sign = "-";
        ++i;
    }
    auto digits = [&] {
        const std::size_t from = i;
        while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
        return text.substr(from, i - from);
    };
    std::string whole = digits(), fraction;
    const bool point = i < text.size() && text[i] == '.';
    if (point) {
        ++i;
        fraction = digits();
    }
    if (whole.empty() && fraction.empty()) return "";
    std::string exponent;
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        exponent = "e";
        ++i;
        if (i < text.size() && (text[i] == '+' || text[i] == '-')) exponent += text[i++];
        const std::string e = digits();
        if (e.empty()) return "";
        exponent += e;
    }
    if (i != text.size()) return "";
    whole.erase(0, std::min(whole.find_first_not_of('0'), whole.size()));
    if (whole.empty()) whole = "0";
    std::string out = sign + whole;
    if (point) out += "." + (fraction.empty() ? std::string("0") : fraction);
    out += exponent;
    return out == text ? "" : out;
}

Override parseOverride(const std::string& assignment) {
    Override o;
    o.assignment = assignment;
    const auto eq = assignment.find('=');
    if (eq == std::string::npos)
        throw InputError("--set " + assignment + ": expected KEY=VALUE (e.g. mesh.blocks.0.cells=[64,64,1])");
    const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
    o.parts = parseKey(key, assignment);
    if (text.empty())
        throw InputError("--set " + assignment + ": VALUE is empty; give JSON (a number, true, [1,2,3], {...}); "
                         "an empty string is \"\"");
    try {
        o.value = nlohmann::json::parse(text);
        return o;
    } catch (const nlohmann::json::parse_error& e) {
        const std::string number = jsonNumberSpelling(text);
        if (!number.empty())
            throw InputError("--set " + assignment + ": VALUE " + text + " is not a JSON number; write " + number);
        if (text.find_first_of("[]{}\",") != std::string::npos) {
            std::string why = e.what();
            const auto colon = why.find(": ", why.find("parse error"));
            if (colon != std::string::npos) why = why.substr(colon + 2);
            throw InputError("--set " + assignment + ": VALUE is not valid JSON: " + why);
        }
    } catch (const nlohmann::json::out_of_range&) {
        throw InputError("--set " + assignment + ": VALUE holds a number out of range: " + text +
                         " (numbers must fit a double)");
    }
    // A bare word such as CICSAM is meant as a string.
    o.value = text;
    return o;
}

}  // namespace numels::dictionary
