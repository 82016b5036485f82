#pragma once
// What the CLI tests share: run rocketsim-cli (ROCKETSIM_CLI) as a child
// process and read a JSON file it wrote.
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>

#include "simcore/json.h"

namespace clitest {

struct Run {
    int code = -1;           ///< exit status; -1 if it crashed or timed out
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

} // namespace clitest
