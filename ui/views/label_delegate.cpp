// SPDX-License-Identifier: MIT
#include "ui/views/label_delegate.h"

#include <QCompleter>
#include <QLineEdit>

namespace motioncuts {

LabelDelegate::LabelDelegate(QObject* parent)
    : QStyledItemDelegate(parent)
{
}

QWidget* LabelDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem& option, const QModelIndex& index) const
{
    QWidget* editor = QStyledItemDelegate::createEditor(parent, option, index);
    if (auto* line = qobject_cast<QLineEdit*>(editor); line && !m_choices.isEmpty()) {
        auto* completer = new QCompleter(m_choices, line);
        completer->setCaseSensitivity(Qt::CaseInsensitive);
        completer->setFilterMode(Qt::MatchContains);
        line->setCompleter(completer);
    }
    return editor;
}

} // namespace motioncuts
