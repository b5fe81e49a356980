#include "live/model_folders_dialog.h"

#include <QInputDialog>
#include <QMessageBox>
#include <QPushButton>
#include <QStringList>
#include <QTimer>

#include "error_line.h"
#include "live/live_controller.h"

namespace apfm::plotter {

bool ModelFoldersDialog::edit(QWidget* parent) {
  bool ok = false;
  const QStringList before = LiveController::modelPaths();
  const QString text = QInputDialog::getMultiLineText(
      parent, QObject::tr("Gazebo model folders"),
      QObject::tr("Folders searched first for a world's model:// URIs, one a line (then "
                  "GAZEBO_MODEL_PATH, GZ_SIM_RESOURCE_PATH, IGN_GAZEBO_RESOURCE_PATH, SDF_PATH, "
                  "the world's folder and its models/ neighbour):"),
      before.join(QLatin1Char('\n')), &ok);
  if (!ok) return false;
  QStringList folders;
  for (const QString& line : text.split(QLatin1Char('\n'))) {
    if (!line.trimmed().isEmpty()) folders << line.trimmed();
  }
  if (folders == before) return false;
  LiveController::setModelPaths(folders);
  return true;
}

bool ModelFoldersDialog::isMissingModel(const QString& message) {
  return message.contains(QLatin1String("' not found; searched: ")) ||
         message.contains(QLatin1String(") not found; searched: "));
}

QString ModelFoldersDialog::buttonText() { return QObject::tr("Gazebo Model Folders…"); }

void ModelFoldersDialog::offer(QWidget* parent, const QString& message,
                               const std::function<void()>& reopen) {
  auto* box = new QMessageBox(QMessageBox::Warning, QObject::tr("Cannot open room"),
                              errorLine(message), QMessageBox::Close, parent);
  box->setInformativeText(
      QObject::tr("Add the folder that holds the model (the folder above the model's own) and "
                  "the world opens again."));
  QPushButton* folders = box->addButton(buttonText(), QMessageBox::AcceptRole);
  box->setDefaultButton(folders);
  box->setAttribute(Qt::WA_DeleteOnClose);
  QObject::connect(box, &QMessageBox::buttonClicked, parent,
                   [parent, folders, reopen](QAbstractButton* clicked) {
                     if (clicked != folders) return;
                     // After the box has closed: the editor is a modal dialog of its own.
                     QTimer::singleShot(0, parent, [parent, reopen] {
                       if (edit(parent)) reopen();
                     });
                   });
  box->open();
}

}  // namespace apfm::plotter
