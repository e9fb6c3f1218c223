/* A GTK 3 window with a grid of buttons, for the input tests: on start it prints where each
 * button is (window coordinates of its centre), and each click prints the button's name. */
#include <gtk/gtk.h>
#include <stdio.h>

enum { columns = 4, rows = 3 };
static GtkWidget* buttons[columns * rows];

static void on_clicked(GtkButton* button, gpointer data) {
    (void)button;
    printf("clicked %s\n", (const char*)data);
    fflush(stdout);
}

static gboolean report_layout(gpointer window) {
    for (int i = 0; i < columns * rows; ++i) {
        GtkAllocation a;
        gtk_widget_get_allocation(buttons[i], &a);
        int x = 0, y = 0;
        gtk_widget_translate_coordinates(buttons[i], GTK_WIDGET(window), a.width / 2, a.height / 2,
                                         &x, &y);
        printf("button %s %d %d %d %d\n", gtk_button_get_label(GTK_BUTTON(buttons[i])), x, y,
               a.width, a.height);
    }
    printf("ready\n");
    fflush(stdout);
    return G_SOURCE_REMOVE;
}

int main(int argc, char** argv) {
    gtk_init(&argc, &argv);
    GtkWidget* window = gtk_window_new(GTK_WINDOW_TOPLEVEL);
    gtk_window_set_title(GTK_WINDOW(window), "gtk-buttons");
    gtk_window_set_default_size(GTK_WINDOW(window), 640, 420);
    g_signal_connect(window, "destroy", G_CALLBACK(gtk_main_quit), NULL);
    GtkWidget* grid = gtk_grid_new();
    gtk_grid_set_row_homogeneous(GTK_GRID(grid), TRUE);
    gtk_grid_set_column_homogeneous(GTK_GRID(grid), TRUE);
    gtk_grid_set_row_spacing(GTK_GRID(grid), 6);
    gtk_grid_set_column_spacing(GTK_GRID(grid), 6);
    for (int i = 0; i < columns * rows; ++i) {
        char* name = g_strdup_printf("b%d", i);
        buttons[i] = gtk_button_new_with_label(name);
        g_signal_connect(buttons[i], "clicked", G_CALLBACK(on_clicked), name);
        gtk_grid_attach(GTK_GRID(grid), buttons[i], i % columns, i / columns, 1, 1);
    }
    gtk_container_add(GTK_CONTAINER(window), grid);
    gtk_widget_show_all(window);
    /* The allocation is final once the first frame is drawn. */
    g_timeout_add(500, report_layout, window);
    gtk_main();
    return 0;
}
