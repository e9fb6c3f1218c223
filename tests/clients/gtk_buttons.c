/* A GTK 3 window with a grid of buttons and a menu button, for the input tests: on start it
 * prints where each button is (window coordinates of its centre), each click prints the
 * button's name, and the menu's item prints when it is activated. A right click anywhere
 * opens a context menu of eight items at the pointer ("context" when it is shown, "activated
 * item-N" for each). With --fullscreen it asks to be fullscreen, with --maximized to be
 * maximized. */
#include <gtk/gtk.h>
#include <stdio.h>

enum { columns = 4, rows = 3 };
static GtkWidget* buttons[columns * rows];
static GtkWidget* menu_button;

static void on_clicked(GtkButton* button, gpointer data) {
    (void)button;
    printf("clicked %s\n", (const char*)data);
    fflush(stdout);
}

static void on_activate(GtkMenuItem* item, gpointer data) {
    (void)item;
    printf("activated %s\n", (const char*)data);
    fflush(stdout);
}

static GtkWidget* context_menu;

static void on_context_shown(GtkWidget* menu, gpointer data) {
    (void)menu;
    (void)data;
    printf("context\n");
    fflush(stdout);
}

static gboolean on_button_press(GtkWidget* widget, GdkEventButton* event, gpointer data) {
    (void)widget;
    (void)data;
    if (event->type != GDK_BUTTON_PRESS || event->button != GDK_BUTTON_SECONDARY) return FALSE;
    gtk_menu_popup_at_pointer(GTK_MENU(context_menu), (GdkEvent*)event);
    return TRUE;
}

static void report(GtkWidget* widget, const char* name, GtkWidget* window) {
    GtkAllocation a;
    gtk_widget_get_allocation(widget, &a);
    int x = 0, y = 0;
    gtk_widget_translate_coordinates(widget, window, a.width / 2, a.height / 2, &x, &y);
    printf("button %s %d %d %d %d\n", name, x, y, a.width, a.height);
}

static gboolean report_layout(gpointer window) {
    for (int i = 0; i < columns * rows; ++i)
        report(buttons[i], gtk_button_get_label(GTK_BUTTON(buttons[i])), GTK_WIDGET(window));
    report(menu_button, "menu", GTK_WIDGET(window));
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
    /* Below the grid, a menu button: its menu is an xdg popup of the window. */
    GtkWidget* menu = gtk_menu_new();
    GtkWidget* item = gtk_menu_item_new_with_label("the only item of the menu");
    g_signal_connect(item, "activate", G_CALLBACK(on_activate), "menu-item");
    gtk_menu_shell_append(GTK_MENU_SHELL(menu), item);
    gtk_widget_show_all(menu);
    menu_button = gtk_menu_button_new();
    gtk_button_set_label(GTK_BUTTON(menu_button), "menu");
    gtk_menu_button_set_popup(GTK_MENU_BUTTON(menu_button), menu);
    gtk_grid_attach(GTK_GRID(grid), menu_button, 0, rows, columns, 1);
    gtk_container_add(GTK_CONTAINER(window), grid);
    context_menu = gtk_menu_new();
    for (int i = 1; i <= 8; ++i) {
        char* label = g_strdup_printf("context item number %d", i);
        GtkWidget* entry = gtk_menu_item_new_with_label(label);
        g_signal_connect(entry, "activate", G_CALLBACK(on_activate), g_strdup_printf("item-%d", i));
        gtk_menu_shell_append(GTK_MENU_SHELL(context_menu), entry);
        g_free(label);
    }
    gtk_widget_show_all(context_menu);
    gtk_menu_attach_to_widget(GTK_MENU(context_menu), window, NULL);
    g_signal_connect(context_menu, "show", G_CALLBACK(on_context_shown), NULL);
    /* Right presses on the buttons reach the window too: the buttons do not take them. */
    gtk_widget_add_events(window, GDK_BUTTON_PRESS_MASK);
    g_signal_connect(window, "button-press-event", G_CALLBACK(on_button_press), NULL);
    /* --fullscreen, --maximized: the window asks before it is first shown. */
    if (argc > 1 && g_strcmp0(argv[1], "--fullscreen") == 0)
        gtk_window_fullscreen(GTK_WINDOW(window));
    if (argc > 1 && g_strcmp0(argv[1], "--maximized") == 0)
        gtk_window_maximize(GTK_WINDOW(window));
    gtk_widget_show_all(window);
    /* The allocation is final once the first frame is drawn. */
    g_timeout_add(500, report_layout, window);
    gtk_main();
    return 0;
}
