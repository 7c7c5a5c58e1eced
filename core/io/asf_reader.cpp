// SPDX-License-Identifier: MIT
#include "core/io/asf_reader.h"

#include "core/io/parse_error.h"
#include "core/io/text_file.h"
#include "core/io/text_scanner.h"
#include "core/skeleton/acclaim_skeleton.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <unordered_map>

namespace motioncuts {

namespace {

bool isKeyword(std::string_view token) { return !token.empty() && token.front() == ':'; }

using ParsedBone = AcclaimBoneDefinition;

// One `parent child...` entry of :hierarchy, kept until all bones are known.
struct HierarchyName {
    std::string name;
    int line = 0;
    int column = 0;
};
struct HierarchyLine {
    HierarchyName parent;
    std::vector<HierarchyName> children;
};

class AsfParser {
public:
    AsfParser(std::string_view text, const std::string& path)
        : m_scanner(text, path, "()")
        , m_path(path)
    {
    }

    Skeleton run();

private:
    void parseUnits();
    void parseDocumentation();
    void parseRoot();
    void parseBonedata();
    void parseBone(int beginLine);
    void parseHierarchy();
    void parseLimits(ParsedBone& bone);
    void build();

    AxisOrder parseAxisOrder(std::string_view token);
    glm::dvec3 nextVec3(std::string_view what, double maxMagnitude = 1e6);
    // Reads the next line of a section; false (line pushed back) at the next keyword or at the end.
    bool nextSectionLine();
    [[noreturn]] void failAt(int line, int column, const std::string& message) const
    {
        throw ParseError(m_path, line, column, message);
    }

    TextScanner m_scanner;
    std::string m_path;
    std::string m_name;
    AcclaimSkeleton m_acclaim;
    Skeleton m_skeleton;
    bool m_haveRoot = false;
    bool m_haveHierarchy = false;
    std::vector<ParsedBone> m_fileBones; // [0] is the root, then bones in file order
    std::vector<int> m_boneLines;  // line of each bone's `begin`
    std::unordered_map<std::string, int> m_byName; // folded name -> index into m_fileBones
    std::vector<HierarchyLine> m_hierarchy;
};

bool AsfParser::nextSectionLine()
{
    if (!m_scanner.nextContentLine())
        return false;
    const std::string_view first = m_scanner.nextToken();
    m_scanner.pushBack();
    if (isKeyword(first))
        return false;
    m_scanner.nextLine();
    return true;
}

glm::dvec3 AsfParser::nextVec3(std::string_view what, double maxMagnitude)
{
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i)
        v[i] = m_scanner.nextDouble(what, maxMagnitude);
    return v;
}

AxisOrder AsfParser::parseAxisOrder(std::string_view token)
{
    AxisOrder order{};
    bool used[3] = {false, false, false};
    bool ok = token.size() == 3;
    for (size_t i = 0; ok && i < 3; ++i) {
        const char c = char(token[i] | 0x20);
        const int axis = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
        ok = axis >= 0 && !used[axis];
        if (ok) {
            used[axis] = true;
            order[i] = axis;
        }
    }
    if (!ok)
        m_scanner.fail("expected an axis order such as XYZ (each of X, Y, Z once), found " + TextScanner::quote(token),
                       token);
    return order;
}

Skeleton AsfParser::run()
{
    ParsedBone root;
    root.name = "root";
    m_fileBones.push_back(root);
    m_boneLines.push_back(0);
    m_byName.emplace("root", 0);

    while (m_scanner.nextContentLine()) {
        const std::string_view token = m_scanner.nextToken();
        if (!isKeyword(token))
            m_scanner.fail("expected a keyword such as :root, :bonedata or :hierarchy, found "
                               + TextScanner::quote(token),
                           token);
        const std::string_view keyword = token.substr(1);
        if (equalsIgnoringCase(keyword, "version")) {
            m_acclaim.version = std::string(m_scanner.restOfLine());
        } else if (equalsIgnoringCase(keyword, "name")) {
            m_name = std::string(m_scanner.restOfLine());
        } else if (equalsIgnoringCase(keyword, "units")) {
            parseUnits();
        } else if (equalsIgnoringCase(keyword, "documentation")) {
            parseDocumentation();
        } else if (equalsIgnoringCase(keyword, "root")) {
            if (m_haveRoot)
                m_scanner.fail("second :root section", token);
            parseRoot();
        } else if (equalsIgnoringCase(keyword, "bonedata")) {
            parseBonedata();
        } else if (equalsIgnoringCase(keyword, "hierarchy")) {
            if (m_haveHierarchy)
                m_scanner.fail("second :hierarchy section", token);
            parseHierarchy();
        } else if (equalsIgnoringCase(keyword, "skin")) {
            m_scanner.restOfLine(); // skin file references do not affect the skeleton
        } else {
            m_scanner.fail("unknown keyword " + TextScanner::quote(token)
                               + "; expected :version, :name, :units, :documentation, :root, :bonedata or :hierarchy",
                           token);
        }
    }
    if (!m_haveRoot)
        failAt(0, 0, "no :root section; expected an ASF skeleton");
    build();
    return std::move(m_skeleton);
}

void AsfParser::parseUnits()
{
    // Items may follow the keyword on its own line or come on the next lines.
    auto parseItems = [this] {
        while (!m_scanner.lineDone()) {
            const std::string_view item = m_scanner.nextToken();
            if (equalsIgnoringCase(item, "mass")) {
                m_acclaim.mass = m_scanner.nextDouble("units mass");
            } else if (equalsIgnoringCase(item, "length")) {
                const std::string_view value = m_scanner.nextToken();
                const double length = m_scanner.toDouble(value.empty() ? item : value, "units length");
                if (!(length > 0.0))
                    m_scanner.fail("units length must be positive, found " + TextScanner::quote(value), value);
                m_acclaim.lengthScale = length;
            } else if (equalsIgnoringCase(item, "angle")) {
                const std::string_view unit = m_scanner.nextToken();
                if (equalsIgnoringCase(unit, "deg") || equalsIgnoringCase(unit, "degree")
                    || equalsIgnoringCase(unit, "degrees"))
                    m_acclaim.anglesInDegrees = true;
                else if (equalsIgnoringCase(unit, "rad") || equalsIgnoringCase(unit, "radian")
                         || equalsIgnoringCase(unit, "radians"))
                    m_acclaim.anglesInDegrees = false;
                else
                    m_scanner.fail("expected 'deg' or 'rad' after 'angle', found " + TextScanner::quote(unit),
                                   unit.empty() ? item : unit);
            } else {
                m_scanner.fail("unknown :units item " + TextScanner::quote(item) + "; expected mass, length or angle",
                               item);
            }
        }
    };
    parseItems();
    while (nextSectionLine())
        parseItems();
}

void AsfParser::parseDocumentation()
{
    // Free text up to the next keyword line; kept as written, one line per line, trimmed.
    std::string text(m_scanner.restOfLine());
    while (m_scanner.nextLine()) {
        std::string_view line = m_scanner.line();
        while (!line.empty() && (line.front() == ' ' || line.front() == '\t'))
            line.remove_prefix(1);
        while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r'))
            line.remove_suffix(1);
        if (!line.empty() && line.front() == ':') {
            m_scanner.pushBack();
            break;
        }
        if (!text.empty())
            text += '\n';
        text += line;
    }
    while (!text.empty() && text.back() == '\n')
        text.pop_back();
    m_acclaim.documentation = std::move(text);
}

void AsfParser::parseRoot()
{
    m_haveRoot = true;
    ParsedBone& root = m_fileBones[0];
    while (nextSectionLine()) {
        const std::string_view item = m_scanner.nextToken();
        if (equalsIgnoringCase(item, "order")) {
            root.dofs.clear();
            while (!m_scanner.lineDone()) {
                const std::string_view name = m_scanner.nextToken();
                const auto channel = channelFromName(name);
                if (!channel)
                    m_scanner.fail("unknown root channel " + TextScanner::quote(name)
                                       + "; expected TX, TY, TZ, RX, RY, RZ",
                                   name);
                for (Channel c : root.dofs)
                    if (c == *channel)
                        m_scanner.fail("root channel " + TextScanner::quote(name) + " listed twice", name);
                root.dofs.push_back(*channel);
            }
        } else if (equalsIgnoringCase(item, "axis")) {
            const std::string_view order = m_scanner.nextToken();
            m_acclaim.rootAxisOrder = parseAxisOrder(order.empty() ? item : order);
        } else if (equalsIgnoringCase(item, "position")) {
            m_acclaim.rootPosition = nextVec3("root position");
        } else if (equalsIgnoringCase(item, "orientation")) {
            m_acclaim.rootOrientation = nextVec3("root orientation");
        } else {
            m_scanner.fail("unknown :root item " + TextScanner::quote(item)
                               + "; expected order, axis, position or orientation",
                           item);
        }
        if (!m_scanner.lineDone()) {
            const std::string_view extra = m_scanner.nextToken();
            m_scanner.fail("unexpected " + TextScanner::quote(extra) + " after root " + std::string(item), extra);
        }
    }
}

void AsfParser::parseBonedata()
{
    while (nextSectionLine()) {
        const std::string_view token = m_scanner.nextToken();
        if (!equalsIgnoringCase(token, "begin"))
            m_scanner.fail("expected 'begin' of a bone in :bonedata, found " + TextScanner::quote(token), token);
        parseBone(m_scanner.lineNumber());
    }
}

void AsfParser::parseBone(int beginLine)
{
    ParsedBone bone;
    bool haveName = false, haveDirection = false, haveLength = false;
    for (;;) {
        if (!nextSectionLine())
            failAt(m_scanner.lineNumber(), 0,
                   "bone starting at line " + std::to_string(beginLine) + " has no 'end'");
        const std::string_view item = m_scanner.nextToken();
        if (equalsIgnoringCase(item, "end"))
            break;
        if (equalsIgnoringCase(item, "begin"))
            m_scanner.fail("'begin' inside the bone starting at line " + std::to_string(beginLine)
                               + "; expected 'end' first",
                           item);
        if (equalsIgnoringCase(item, "id")) {
            bone.bone.id = m_scanner.nextInt("bone id");
        } else if (equalsIgnoringCase(item, "name")) {
            const std::string_view name = m_scanner.nextToken();
            if (name.empty())
                m_scanner.fail("expected a bone name after 'name'", item);
            if (haveName)
                m_scanner.fail("second 'name' in one bone", name);
            const auto [it, inserted] = m_byName.emplace(foldedCase(name), int(m_fileBones.size()));
            if (!inserted)
                m_scanner.fail("duplicate bone name " + TextScanner::quote(name)
                                   + (it->second == 0 ? std::string(" (the root is always called root)")
                                                      : " (first defined at line " + std::to_string(m_boneLines[size_t(it->second)]) + ")"),
                               name);
            bone.name = std::string(name);
            haveName = true;
        } else if (equalsIgnoringCase(item, "direction")) {
            bone.bone.direction = nextVec3("bone direction");
            const double norm = glm::length(bone.bone.direction);
            if (!(norm > 1e-12))
                m_scanner.fail("zero-length direction; expected a non-zero vector", item);
            if (std::abs(norm - 1.0) > 1e-6)
                bone.bone.direction /= norm;
            haveDirection = true;
        } else if (equalsIgnoringCase(item, "length")) {
            const std::string_view value = m_scanner.nextToken();
            bone.bone.length = m_scanner.toDouble(value.empty() ? item : value, "bone length");
            if (bone.bone.length < 0.0)
                m_scanner.fail("negative bone length " + TextScanner::quote(value) + "; expected >= 0", value);
            haveLength = true;
        } else if (equalsIgnoringCase(item, "axis")) {
            bone.bone.axis = nextVec3("bone axis");
            const std::string_view order = m_scanner.nextToken();
            bone.bone.axisOrder = order.empty() ? AxisOrder{0, 1, 2} : parseAxisOrder(order);
        } else if (equalsIgnoringCase(item, "dof")) {
            bone.dofs.clear();
            while (!m_scanner.lineDone()) {
                const std::string_view name = m_scanner.nextToken();
                const auto channel = channelFromName(name);
                if (!channel)
                    m_scanner.fail("unknown dof " + TextScanner::quote(name) + "; expected rx, ry, rz, tx, ty, tz or l",
                                   name);
                for (Channel c : bone.dofs)
                    if (c == *channel)
                        m_scanner.fail("dof " + TextScanner::quote(name) + " listed twice", name);
                bone.dofs.push_back(*channel);
            }
            if (bone.dofs.empty())
                m_scanner.fail("'dof' without channels; expected e.g. 'dof rx ry rz'", item);
        } else if (equalsIgnoringCase(item, "limits")) {
            parseLimits(bone);
        } else if (equalsIgnoringCase(item, "bodymass") || equalsIgnoringCase(item, "cofmass")) {
            m_scanner.nextDouble(item); // accepted and ignored: no use for masses here
        } else {
            m_scanner.fail("unknown bone item " + TextScanner::quote(item)
                               + "; expected id, name, direction, length, axis, dof, limits or end",
                           item);
        }
        if (!m_scanner.lineDone()) {
            const std::string_view extra = m_scanner.nextToken();
            m_scanner.fail("unexpected " + TextScanner::quote(extra) + " after bone " + std::string(item), extra);
        }
    }
    const std::string label = haveName ? "bone " + TextScanner::quote(bone.name) : std::string("bone");
    if (!haveName)
        failAt(beginLine, 0, "bone has no 'name'");
    if (!haveDirection)
        failAt(beginLine, 0, label + " has no 'direction'");
    if (!haveLength)
        failAt(beginLine, 0, label + " has no 'length'");
    if (!bone.bone.limits.empty() && bone.bone.limits.size() != bone.dofs.size())
        failAt(beginLine, 0, label + " has 'limits' for a different number of dofs than its 'dof' line");
    m_fileBones.push_back(std::move(bone));
    m_boneLines.push_back(beginLine);
}

void AsfParser::parseLimits(ParsedBone& bone)
{
    if (bone.dofs.empty())
        m_scanner.fail("'limits' before 'dof'; expected the dof line first");
    auto limitValue = [this](std::string_view token) {
        if (equalsIgnoringCase(token, "inf") || equalsIgnoringCase(token, "+inf"))
            return std::numeric_limits<double>::infinity();
        if (equalsIgnoringCase(token, "-inf"))
            return -std::numeric_limits<double>::infinity();
        return m_scanner.toDouble(token, "limit", 1e9);
    };
    bone.bone.limits.clear();
    // (min max) pairs, one per dof, spanning lines.
    for (size_t i = 0; i < bone.dofs.size(); ++i) {
        double pair[2];
        for (double& value : pair) {
            while (m_scanner.lineDone()) {
                if (!nextSectionLine() || [&] {
                        const std::string_view peek = m_scanner.nextToken();
                        m_scanner.pushBack();
                        m_scanner.nextLine();
                        return peek.empty() || !(peek.front() == '-' || peek.front() == '+' || peek.front() == '.'
                                                 || (peek.front() >= '0' && peek.front() <= '9')
                                                 || equalsIgnoringCase(peek, "inf"));
                    }())
                    m_scanner.fail("'limits' has " + std::to_string(i) + " (min max) pairs; expected "
                                   + std::to_string(bone.dofs.size()) + ", one per dof");
            }
            value = limitValue(m_scanner.nextToken());
        }
        bone.bone.limits.emplace_back(pair[0], pair[1]);
    }
}

void AsfParser::parseHierarchy()
{
    m_haveHierarchy = true;
    if (!nextSectionLine())
        failAt(m_scanner.lineNumber(), 0, ":hierarchy has no 'begin'");
    {
        const std::string_view token = m_scanner.nextToken();
        if (!equalsIgnoringCase(token, "begin"))
            m_scanner.fail("expected 'begin' after :hierarchy, found " + TextScanner::quote(token), token);
    }
    const int beginLine = m_scanner.lineNumber();
    for (;;) {
        if (!nextSectionLine())
            failAt(m_scanner.lineNumber(), 0, ":hierarchy starting at line " + std::to_string(beginLine) + " has no 'end'");
        const std::string_view parent = m_scanner.nextToken();
        if (equalsIgnoringCase(parent, "end"))
            break;
        HierarchyLine entry;
        entry.parent = {std::string(parent), m_scanner.lineNumber(), m_scanner.columnOf(parent)};
        while (!m_scanner.lineDone()) {
            const std::string_view child = m_scanner.nextToken();
            entry.children.push_back({std::string(child), m_scanner.lineNumber(), m_scanner.columnOf(child)});
        }
        m_hierarchy.push_back(std::move(entry));
    }
}

void AsfParser::build()
{
    const size_t n = m_fileBones.size();
    std::vector<int> parentOf(n, -1);
    std::vector<int> parentLine(n, 0);
    auto resolve = [this](const HierarchyName& ref) {
        const auto it = m_byName.find(foldedCase(ref.name));
        if (it == m_byName.end())
            failAt(ref.line, ref.column,
                   "bone " + TextScanner::quote(ref.name) + " in :hierarchy is not defined in :bonedata");
        return it->second;
    };
    for (const HierarchyLine& entry : m_hierarchy) {
        const int parent = resolve(entry.parent);
        for (const HierarchyName& ref : entry.children) {
            const int child = resolve(ref);
            if (child == 0)
                failAt(ref.line, ref.column, "root cannot be the child of another bone");
            if (child == parent)
                failAt(ref.line, ref.column, "bone " + TextScanner::quote(ref.name) + " is its own parent");
            if (parentOf[size_t(child)] >= 0)
                failAt(ref.line, ref.column,
                       "bone " + TextScanner::quote(ref.name) + " already has parent "
                           + TextScanner::quote(m_fileBones[size_t(parentOf[size_t(child)])].name) + " (line "
                           + std::to_string(parentLine[size_t(child)]) + "); a bone has one parent");
            parentOf[size_t(child)] = parent;
            parentLine[size_t(child)] = ref.line;
        }
    }

    // Kahn's algorithm, smallest file index first: the file order survives whenever it is
    // already topological. Iterative, so a 10,000-deep chain is no problem.
    std::vector<std::vector<int>> children(n);
    for (size_t i = 1; i < n; ++i)
        if (parentOf[i] >= 0)
            children[size_t(parentOf[i])].push_back(int(i));
    std::vector<int> order;
    order.reserve(n);
    std::priority_queue<int, std::vector<int>, std::greater<>> ready;
    ready.push(0);
    while (!ready.empty()) {
        const int bone = ready.top();
        ready.pop();
        order.push_back(bone);
        for (int child : children[size_t(bone)])
            ready.push(child);
    }

    if (order.size() != n) {
        std::vector<char> reached(n, 0);
        for (int bone : order)
            reached[size_t(bone)] = 1;
        size_t first = 1;
        while (reached[first])
            ++first;
        // Walk up from the first unreached bone: either the chain stops at a bone with no
        // parent, or it loops (a cycle).
        std::vector<int> stamp(n, -1);
        int bone = int(first);
        int steps = 0;
        while (bone >= 0 && stamp[size_t(bone)] < 0) {
            stamp[size_t(bone)] = steps++;
            bone = parentOf[size_t(bone)];
        }
        const std::string& name = m_fileBones[first].name;
        if (bone < 0) {
            int top = int(first);
            while (parentOf[size_t(top)] >= 0)
                top = parentOf[size_t(top)];
            const std::string& topName = m_fileBones[size_t(top)].name;
            failAt(m_boneLines[size_t(top)], 0,
                   "bone " + TextScanner::quote(name) + " is never reached from root: "
                       + (top == int(first) ? std::string("it has") : TextScanner::quote(topName) + ", its ancestor, has")
                       + " no parent in :hierarchy");
        }
        std::string cycle = m_fileBones[size_t(bone)].name;
        int count = 0;
        for (int b = parentOf[size_t(bone)]; b != bone; b = parentOf[size_t(b)]) {
            if (++count > 8) {
                cycle += " <- ...";
                break;
            }
            cycle += " <- " + m_fileBones[size_t(b)].name;
        }
        cycle += " <- " + m_fileBones[size_t(bone)].name;
        failAt(parentLine[size_t(bone)], 0, "hierarchy cycle: " + cycle + " (bone " + TextScanner::quote(name)
                                                + " is never reached from root)");
    }

    std::vector<int> newIndex(n, -1);
    for (size_t i = 0; i < n; ++i)
        newIndex[size_t(order[i])] = int(i);
    std::vector<ParsedBone> bones;
    bones.reserve(n);
    for (int old : order) {
        ParsedBone bone = std::move(m_fileBones[size_t(old)]);
        bone.parent = old == 0 ? -1 : newIndex[size_t(parentOf[size_t(old)])];
        bones.push_back(std::move(bone));
    }
    m_skeleton = skeletonFromAcclaim(m_name, m_acclaim, std::move(bones));
}

} // namespace

Skeleton AsfReader::readFile(const std::string& path)
{
    const TextFile text = TextFile::read(path);
    return parse(text, path);
}

Skeleton AsfReader::parse(std::string_view text, const std::string& pathForErrors)
{
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        throw ParseError(pathForErrors, 0, 0, "empty file; expected an ASF skeleton");
    AsfParser parser(text, pathForErrors);
    return parser.run();
}

} // namespace motioncuts
