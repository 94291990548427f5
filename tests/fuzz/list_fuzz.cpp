// SPDX-License-Identifier: GPL-3.0-or-later
// Item list files (config/lists/*.xml, loadItemList): nested sub-lists, images, CustomList
// regions.
#include "fuzzinput.h"

#include "quadrobot/core/config.h"

#include <algorithm>

using namespace quadrobot;

namespace {
// Sub-lists are nested <item> elements; the loader promises each one ends with Back.
int depth(const QList<ListItem> &items, int level) {
    int deepest = level;
    for (const ListItem &item : items) {
        if (!item.children.isEmpty()) {
            if (!item.children.last().isBack)
                quadrobot::fuzz::fail("a sub-list without its Back item");
            deepest = std::max(deepest, depth(item.children, level + 1));
        }
    }
    return deepest;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const QString path = quadrobot::fuzz::scratchFile(quadrobot::fuzz::bytes(data, size), ".xml");
    const ListLoadResult result = loadItemList(path);
    if (!result.list && result.errors.isEmpty())
        quadrobot::fuzz::fail("list rejected without an error");
    if (result.list)
        depth(result.list->items, 0);
    return 0;
}
