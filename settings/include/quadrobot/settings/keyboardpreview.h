// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/keyboardlayout.h"

#include <QMap>
#include <QWidget>

#include <memory>

namespace quadrobot {
class TextInputScreen;
}

namespace quadrobot::settings {

/// "Try it" for a keyboard layout: the app's own TextInputScreen built from the edited
/// layout (as loadKeyboardLayout read it, with the screen's options such as
/// deleteAfterLastKey), drawn in navigation order with the typed text above, so the
/// therapist types with the layout before saving it — multi-tap groups, the Delete key the
/// loader adds and Delete re-placement included.
///
/// Keyboard (a switch user's two commands): Right/Down = moveForward, Left/Up =
/// moveBackward, Space/Return = selectCurrent. Mouse: a click selects the key under it.
class KeyboardPreview : public QWidget {
    Q_OBJECT
public:
    explicit KeyboardPreview(QWidget *parent = nullptr);
    ~KeyboardPreview() override;

    /// A new layout (nullopt: the edited one does not load; the reason is shown instead)
    /// with the screen attributes of the TextInput screen that will use it.
    void setLayout(const std::optional<KeyboardLayout> &layout,
                   const QMap<QString, QString> &screenProperties, const QString &problem);
    /// The screen being tried (nullptr when the layout does not load).
    TextInputScreen *screen() const { return m_screen.get(); }
    QString typedText() const;

    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;

private:
    /// Where navigation index \a index is drawn; empty when it is not a key.
    QRect keyRect(int index) const;
    QRect textRect() const;

    std::unique_ptr<TextInputScreen> m_screen;
    QString m_problem;
};

} // namespace quadrobot::settings
