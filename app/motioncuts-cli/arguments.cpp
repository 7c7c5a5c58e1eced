// SPDX-License-Identifier: MIT
#include "arguments.h"

#include <charconv>
#include <system_error>

namespace motioncuts::cli {

Arguments::Arguments(const std::vector<std::string>& args, std::set<std::string> valued, std::set<std::string> flags)
{
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.size() < 3 || arg.rfind("--", 0) != 0) {
            m_positionals.push_back(arg);
            continue;
        }
        std::string name = arg.substr(2);
        std::optional<std::string> inlineValue;
        if (const auto eq = name.find('='); eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name.resize(eq);
        }
        if (flags.count(name)) {
            if (inlineValue)
                throw UsageError{"option --" + name + " takes no value"};
            m_options.emplace_back(name, "");
        } else if (valued.count(name)) {
            if (!inlineValue) {
                if (i + 1 >= args.size())
                    throw UsageError{"option --" + name + " needs a value"};
                inlineValue = args[++i];
            }
            m_options.emplace_back(name, *inlineValue);
        } else {
            throw UsageError{"unknown option --" + name};
        }
    }
}

bool Arguments::has(const std::string& name) const
{
    for (const auto& [key, v] : m_options)
        if (key == name)
            return true;
    return false;
}

std::optional<std::string> Arguments::value(const std::string& name) const
{
    std::optional<std::string> last;
    for (const auto& [key, v] : m_options)
        if (key == name)
            last = v;
    return last;
}

std::vector<std::string> Arguments::values(const std::string& name) const
{
    std::vector<std::string> all;
    for (const auto& [key, v] : m_options)
        if (key == name)
            all.push_back(v);
    return all;
}

std::string Arguments::required(const std::string& name) const
{
    auto v = value(name);
    if (!v)
        throw UsageError{"missing required option --" + name};
    return *v;
}

double Arguments::number(const std::string& name, double fallback) const
{
    const auto v = value(name);
    if (!v)
        return fallback;
    double result = 0;
    const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), result);
    if (ec != std::errc() || end != v->data() + v->size())
        throw UsageError{"option --" + name + " expects a number, got '" + *v + "'"};
    return result;
}

int Arguments::integer(const std::string& name, int fallback) const
{
    const auto v = value(name);
    if (!v)
        return fallback;
    int result = 0;
    const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), result);
    if (ec != std::errc() || end != v->data() + v->size())
        throw UsageError{"option --" + name + " expects an integer, got '" + *v + "'"};
    return result;
}

} // namespace motioncuts::cli
