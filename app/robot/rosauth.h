#pragma once
/// The rosauth MAC that rosbridge's `auth` op carries, shared by the server and the client:
/// hex SHA-512 of secret + client + dest + rand + t + level + end (t and end in seconds).

#include <QCryptographicHash>
#include <QString>

namespace samuel::app {

/// The MAC a client sends and the server recomputes.
inline QString rosauthMac(const QString& secret, const QString& client, const QString& dest,
                          const QString& rand, qint64 t, const QString& level, qint64 end) {
    const QString text =
        secret + client + dest + rand + QString::number(t) + level + QString::number(end);
    return QString::fromLatin1(
        QCryptographicHash::hash(text.toUtf8(), QCryptographicHash::Sha512).toHex());
}

}  // namespace samuel::app
