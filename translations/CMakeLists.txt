# translations: Qt Linguist .ts files of the desktop app. They are compiled and embedded into
# offroad_widgets by translations.cmake (included from widgets/CMakeLists.txt, where the target
# lives); refresh them from the sources with translations/update.sh.
