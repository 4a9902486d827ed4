#include <handson/records/Password.h>

#include <QByteArray>
#include <QCryptographicHash>
#include <QPasswordDigestor>
#include <QRandomGenerator>
#include <QString>
#include <QStringList>

#include <atomic>

namespace handson::records {
namespace {

constexpr int kSaltBytes = 16;
constexpr int kKeyBytes = 32;

std::atomic<long long> work{0};

QByteArray derive(const std::string& password, const QByteArray& salt, int iterations) {
    work += iterations;
    return QPasswordDigestor::deriveKeyPbkdf2(QCryptographicHash::Sha256,
                                              QByteArray::fromStdString(password), salt, iterations,
                                              kKeyBytes);
}

}  // namespace

long long passwordWork() {
    return work.load();
}

std::string hashPassword(const std::string& password, int iterations) {
    QByteArray salt(kSaltBytes, '\0');
    QRandomGenerator::system()->generate(salt.begin(), salt.end());
    const QByteArray key = derive(password, salt, iterations);
    return "pbkdf2-sha256$" + std::to_string(iterations) + "$" + salt.toBase64().toStdString() +
           "$" + key.toBase64().toStdString();
}

bool verifyPassword(const std::string& password, const std::string& stored) {
    const QStringList parts = QString::fromStdString(stored).split('$');
    if (parts.size() != 4 || parts[0] != "pbkdf2-sha256") return false;
    bool ok = false;
    const int iterations = parts[1].toInt(&ok);
    if (!ok || iterations < 1) return false;
    const QByteArray salt = QByteArray::fromBase64(parts[2].toLatin1());
    const QByteArray expected = QByteArray::fromBase64(parts[3].toLatin1());
    if (salt.isEmpty() || expected.size() != kKeyBytes) return false;
    const QByteArray got = derive(password, salt, iterations);
    unsigned char diff = 0;
    for (int i = 0; i < kKeyBytes; ++i)
        diff |= static_cast<unsigned char>(got[i] ^ expected[i]);
    return diff == 0;
}

}  // namespace handson::records
