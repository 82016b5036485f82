#pragma once
// What the CLI tests share: run rocketsim-cli (ROCKETSIM_CLI) as a child
// process and read a JSON file it wrote.
#include <QFile>
#include <QRegularExpression>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <fstream>
#include <sstream>
#include <string>

#include "simcore/core/json.h"

namespace clitest {

struct Run {
    int code = -1; ///< exit status; -1 if it crashed or timed out
    QString out, err;
};

inline Run cli(const QStringList& args, int timeoutMs = 900000)
{
    QProcess p;
    p.start(QStringLiteral(ROCKETSIM_CLI), args);
    Run r;
    if (!p.waitForFinished(timeoutMs))
        return r;
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

/// The parsed file; a null Json if it cannot be read.
inline simcore::Json readJson(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return simcore::Json();
    return simcore::Json::parse(f.readAll().toStdString());
}

/// A file's bytes ("" if it cannot be read).
inline std::string readAll(const QString& path)
{
    std::ifstream in(path.toStdString(), std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// The summary JSON with the wall-clock and machine-dependent fields
/// removed (they legitimately differ between two identical runs).
inline std::string stableSummary(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return "<missing " + path.toStdString() + ">";
    const QString text = QString::fromUtf8(f.readAll());
    QStringList kept;
    static const QRegularExpression volatileKey(QStringLiteral("^\\s*\"(threads|wall_s|runs_per_s)\"\\s*:"));
    for (const QString& line : text.split(QLatin1Char('\n')))
        if (!volatileKey.match(line).hasMatch())
            kept << line;
    return kept.join(QLatin1Char('\n')).toStdString();
}

/// The <Run> elements of an output XML (its prolog holds a time stamp).
inline std::string xmlRuns(const QString& path)
{
    const std::string s = readAll(path);
    const auto a = s.find("<Runs>"), b = s.rfind("</Runs>");
    if (a == std::string::npos || b == std::string::npos)
        return "<no runs in " + path.toStdString() + ">";
    return s.substr(a, b - a);
}

} // namespace clitest
