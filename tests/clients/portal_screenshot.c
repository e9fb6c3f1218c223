/* Takes a screenshot through xdg-desktop-portal as a sandboxed app would
 * (org.freedesktop.portal.Screenshot, not interactive), and prints the picture's URI
 * ("uri file:///..."), or "response N" when the portal refuses. It stays on the bus until
 * the answer comes: the portal closes the request of a caller that leaves. */
#include <gio/gio.h>
#include <stdio.h>

static GMainLoop* loop;
static int status = 1;

static void on_response(GDBusConnection* bus, const gchar* sender, const gchar* path,
                        const gchar* interface, const gchar* signal, GVariant* params,
                        gpointer data) {
    (void)bus, (void)sender, (void)path, (void)interface, (void)signal, (void)data;
    guint32 response = 2;
    GVariant* results = NULL;
    g_variant_get(params, "(u@a{sv})", &response, &results);
    const gchar* uri = NULL;
    if (response == 0 && g_variant_lookup(results, "uri", "&s", &uri)) {
        printf("uri %s\n", uri);
        status = 0;
    } else {
        printf("response %u\n", response);
    }
    fflush(stdout);
    g_variant_unref(results);
    g_main_loop_quit(loop);
}

static gboolean on_timeout(gpointer data) {
    (void)data;
    fprintf(stderr, "portal-screenshot: no answer\n");
    g_main_loop_quit(loop);
    return G_SOURCE_REMOVE;
}

int main(void) {
    GError* error = NULL;
    GDBusConnection* bus = g_bus_get_sync(G_BUS_TYPE_SESSION, NULL, &error);
    if (!bus) {
        fprintf(stderr, "portal-screenshot: %s\n", error->message);
        return 1;
    }
    /* The request's path is known before the call (the handle token and the caller's
     * name), so the answer cannot come before the subscription. */
    gchar* sender = g_strdup(g_dbus_connection_get_unique_name(bus) + 1);
    for (gchar* c = sender; *c; ++c)
        if (*c == '.') *c = '_';
    gchar* path = g_strdup_printf("/org/freedesktop/portal/desktop/request/%s/bubbles", sender);
    g_dbus_connection_signal_subscribe(bus, "org.freedesktop.portal.Desktop",
                                       "org.freedesktop.portal.Request", "Response", path, NULL,
                                       G_DBUS_SIGNAL_FLAGS_NO_MATCH_RULE, on_response, NULL, NULL);
    GVariantBuilder options;
    g_variant_builder_init(&options, G_VARIANT_TYPE("a{sv}"));
    g_variant_builder_add(&options, "{sv}", "handle_token", g_variant_new_string("bubbles"));
    g_variant_builder_add(&options, "{sv}", "interactive", g_variant_new_boolean(FALSE));
    GVariant* reply = g_dbus_connection_call_sync(
        bus, "org.freedesktop.portal.Desktop", "/org/freedesktop/portal/desktop",
        "org.freedesktop.portal.Screenshot", "Screenshot", g_variant_new("(sa{sv})", "", &options),
        G_VARIANT_TYPE("(o)"), G_DBUS_CALL_FLAGS_NONE, 20000, NULL, &error);
    if (!reply) {
        fprintf(stderr, "portal-screenshot: %s\n", error->message);
        return 1;
    }
    g_variant_unref(reply);
    loop = g_main_loop_new(NULL, FALSE);
    g_timeout_add_seconds(20, on_timeout, NULL);
    g_main_loop_run(loop);
    g_free(path);
    g_free(sender);
    return status;
}
