# translations: Qt Linguist .ts files of the desktop app (with the widgets library, issue 5).
