// SPDX-License-Identifier: MIT
#pragma once

#include <QStringList>
#include <QStyledItemDelegate>

namespace motioncuts {

/// Edits a segment's behaviour name with the names already in use and the ground truth's
/// labels offered as completions, so one behaviour is not typed three ways.
class LabelDelegate : public QStyledItemDelegate {
    Q_OBJECT
public:
    explicit LabelDelegate(QObject* parent = nullptr);

    void setChoices(const QStringList& choices) { m_choices = choices; }
    const QStringList& choices() const { return m_choices; }

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option, const QModelIndex& index) const override;

private:
    QStringList m_choices;
};

} // namespace motioncuts
