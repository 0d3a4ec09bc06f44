// The ImGui renderer of a panel record: each item kind drawn by its widget (ui/widgets.hpp,
// ui/plot.hpp), in the record's order. The browser edition draws the same items as HTML.
#include "app/probe.hpp"
#include "app/record.hpp"
#include "ui/plot.hpp"
#include "ui/widgets.hpp"

namespace ms::panel {

void drawRecord(const Record& record) {
    for (const Item& item : record.items()) {
        switch (item.kind) {
            case Kind::Heading: ui::heading(item.text.c_str()); break;
            case Kind::Formula: ui::formula(item.text); break;
            case Kind::Note: ui::note(item.text); break;
            case Kind::Warning: ui::warning(item.text); break;
            case Kind::Vector:
                if (item.size == 3) ui::vector(item.text.c_str(), glm::vec3(item.vector), item.decimals);
                else ui::vector(item.text.c_str(), item.vector, item.decimals);
                break;
            case Kind::Matrix:
                if (item.size == 3) ui::matrix(item.text.c_str(), glm::mat3(item.matrix), item.highlight, item.decimals);
                else ui::matrix(item.text.c_str(), item.matrix, item.highlight, item.decimals);
                break;
            case Kind::SymbolicMatrix: {
                std::vector<const char*> cells;
                for (const std::string& c : item.cells) cells.push_back(c.c_str());
                ui::matrixSymbolic(item.text.c_str(), cells.data(), item.rows, item.cols);
                break;
            }
            case Kind::Plot: ui::plot(item.text.c_str(), item.series, item.colors, item.yMin, item.yMax, item.t); break;
            case Kind::Readout: drawReadout(item.text); break;
        }
    }
}

}  // namespace ms::panel
